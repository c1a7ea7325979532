"""Instructions per exported `f_*`/`g_*` function of one library, from `objdump -d`, `objdump -R`
and `nm -D` (run by count.sh). A function's own instructions (not `ret` or padding), plus those of
the functions it calls (one level, through direct calls and the GOT), printed as `own + called`;
calls to rare paths (frames3d's `kernels::cold`, `regular_inverse`, the checked affine inverse,
`normalize_rare`, `normalize_or_rare`, the rescaled slerp and nlerp) and panics
are not counted (rare paths mark the row `†`)."""
import re
import sys

disasm, relocs, symbols = (open(p).read() for p in sys.argv[1:4])
got = {}
for m in re.finditer(r"^0*([0-9a-f]+) R_\w+ +\*ABS\*\+0x0*([0-9a-f]+)", relocs, re.M):
    got[m[1]] = m[2]
name, size, calls = {}, {}, {}
addr = None
skip = re.compile(r"\t(ret|int3|nop|xchg +%ax,%ax|cs nopw|data16)")
for line in disasm.splitlines():
    head = re.match(r"^0*([0-9a-f]+) <(.*)>:$", line)
    if head:
        addr = head[1]
        name[addr], size[addr], calls[addr] = head[2], 0, set()
        continue
    if not line.strip():
        addr = None
        continue
    if addr is None or "\t" not in line:
        continue
    if not skip.search(line):
        size[addr] += 1
    direct = re.search(r"\t(call|bl|b|jmp)\s+0*([0-9a-f]+) <([^>+]*)>$", line)
    via_got = re.search(r"\tcall\s+\*0x[0-9a-f]+\(%rip\)\s+# 0*([0-9a-f]+) ", line)
    if direct:
        calls[addr].add(direct[2])
    elif via_got and via_got[1] in got:
        calls[addr].add(got[via_got[1]])

rare = re.compile(r"4cold|regular_inverse|inverse_checked|normalize(_or)?_rare|_rescaled")
for m in re.finditer(r"^0*([0-9a-f]+) \w ([fg]_\w+)$", symbols, re.M):
    a, export = m[1], m[2]
    own, called, mark = size.get(a, 0), 0, ""
    for c in calls.get(a, ()):
        if "panic" in name.get(c, ""):
            continue
        if rare.search(name.get(c, "")):
            mark = "†"
        else:
            called += size.get(c, 0)
    print(export, f"{own}{f' + {called}' if called else ''}{mark}", sep="\t")
