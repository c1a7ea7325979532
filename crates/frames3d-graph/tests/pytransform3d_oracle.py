"""The oracle for tests/urdf.rs: pytransform3d's UrdfTransformManager on a URDF file.

Reads JSON from standard input, {"urdf": PATH, "pairs": [[TARGET, SOURCE], ...],
"cases": [{JOINT: VALUE, ...}, ...]}, and prints a JSON list with, for each case (the joints
set to those positions), a list with, for each pair, the 4x4 matrix (rows) that maps SOURCE
coordinates to TARGET coordinates (pytransform3d's get_transform(SOURCE, TARGET)).
"""

import json
import sys

from pytransform3d.urdf import UrdfTransformManager


def main():
    request = json.load(sys.stdin)
    with open(request["urdf"]) as f:
        text = f.read()
    tm = UrdfTransformManager()
    tm.load_urdf(text)
    out = []
    for positions in request["cases"]:
        for joint, value in positions.items():
            tm.set_joint(joint, value)
        out.append([tm.get_transform(source, target).tolist() for target, source in request["pairs"]])
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
