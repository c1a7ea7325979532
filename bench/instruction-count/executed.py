"""Instructions executed per call, counted by qemu (`-d in_asm,exec,nochain`: each translated
block's instructions, and each block's every execution), for one exported function of
libinstruction_count.so on fixed inputs (driver.c), on aarch64 (the NEON build) and x86-64
(SSE2): the common path a call takes where count.py counts every instruction of the code. Per call: (E(2K) − E(K)) / K of
the function less the same of an empty one, so the loop's and the call's own instructions and
the `ret` are not counted, as in count.py. Run by executed.sh."""
import re
import subprocess
import sys
import tempfile

# (qemu, driver, library) for aarch64, then for x86-64.
TARGETS = [("qemu-aarch64", *sys.argv[1:3]), ("qemu-x86_64", *sys.argv[3:5])]
only = sys.argv[5] if len(sys.argv) > 5 else ""  # the rows whose operation contains this
K = 100  # K and 2K of the same number of digits, so that reading them costs the same

# (operation, input kind, what the row says about the input); the functions f_op, g_op and,
# where it exists, g_op_checked.
ROWS = [
    ("mat3_mul", "mat3gen", ""), ("mat3_mul_vec3", "mat3gen", ""), ("mat3_determinant", "mat3gen", ""),
    ("mat3_inverse", "mat3rot", "a rotation"), ("mat3_inverse", "mat3gen", "a general matrix"),
    ("mat3_inverse", "mat3thin", "a rotation of diag(1, 0.05, 0.05)"),
    ("mat4_mul", "mat4gen", ""), ("mat4_mul_vec4", "mat4gen", ""), ("mat4_determinant", "mat4gen", ""),
    ("mat4_inverse", "affine", "a rotation and translation"), ("mat4_inverse", "mat4gen", "a general matrix"),
    ("quat_mul", "quat", ""), ("quat_mul_vec3", "quat", ""),
    ("quat_from_mat3", "mat3rot", "a rotation"), ("quat_slerp", "quat", "30° and 45° turns, t = 0.3"),
    ("affine3a_mul", "affine", ""), ("affine3a_point", "affine", ""), ("affine3a_inverse", "affine", "a rotation and translation"),
    ("affine3a_inverse", "affinethin", "the same of diag(1, 0.05, 0.05)"),
    ("vec3a_cross", "vec", ""), ("vec3a_dot", "vec", ""), ("vec3a_normalize_or_zero", "vec", "(1, 2, 3)"),
    ("affine_mul", "transform", ""), ("rotation_about", "axis", "axis (1, 2, 3), 0.3 rad"),
]

symbols = subprocess.run(["nm", "-D", "--defined-only", TARGETS[1][2]], capture_output=True, text=True).stdout
exported = set(re.findall(r" T (\w+)$", symbols, re.M))


def executed(target, function, k, kind):
    qemu, driver, lib = target
    with tempfile.NamedTemporaryFile("r", suffix=".log") as log:
        subprocess.run([qemu, "-L", "/usr/aarch64-linux-gnu", "-d", "in_asm,exec,nochain", "-D", log.name,
                        driver, lib, function, str(k), kind], check=True, capture_output=True)
        text = log.read()
    size, start = {}, None
    for line in text.splitlines():
        m = re.match(r"^0x0*([0-9a-f]+):\s", line)
        if line.startswith("IN:"):
            start = None
        elif m and start is None:
            start = m[1]
            size[start] = 1
        elif m:
            size[start] += 1
        elif not line.strip():
            start = None
    return sum(size[pc] for pc in re.findall(r"^Trace \d+: \S+ \[[0-9a-f]+/0*([0-9a-f]+)/", text, re.M))


def per_call(target, function, kind):
    def loop(f):
        e = [executed(target, f, k * K, kind) for k in (1, 2, 3)]
        # The same count for each K more calls, or the count is not one path's.
        assert e[2] - e[1] == e[1] - e[0], (f, kind, e)
        return (e[1] - e[0]) / K

    per = loop(function) - loop("-")
    assert per == int(per), (function, kind, per)
    return int(per)


print("| operation (input) | aarch64: frames3d, NEON | glam | glam + checks | x86-64: frames3d | glam | glam + checks |")
print("|---|---|---|---|---|---|---|")
for op, kind, note in (r for r in ROWS if only in r[0]):
    cells = [str(per_call(t, f"{p}_{op}{s}", kind)) if f"{p}_{op}{s}" in exported else "—"
             for t in TARGETS for p, s in (("f", ""), ("g", ""), ("g", "_checked"))]
    print(f"| {op}{f' ({note})' if note else ''} | " + " | ".join(cells) + " |")
