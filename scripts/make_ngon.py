#!/usr/bin/env python3
"""Writes one regular n-gon in the plane z = 0 (unit circumradius) as an OBJ: the single-face
mesh that the size budget of the shape space (`MAX_PRODUCT_WORK` in
crates/polyaffine/src/shape_space/null_space.rs) and its figures are about. Python standard
library only.

    python3 scripts/make_ngon.py 1000 ngon1000.obj
    /usr/bin/time -v target/release/polyaffine explore ngon1000.obj -o ngon1000-explore
"""

import math
import sys


def main():
    n, out = int(sys.argv[1]), sys.argv[2]
    if n < 3:
        sys.exit("make_ngon.py: n must be at least 3")
    lines = []
    for i in range(n):
        a = 2 * math.pi * i / n
        lines.append(f"v {math.cos(a)!r} {math.sin(a)!r} 0\n")
    lines.append("f " + " ".join(str(i + 1) for i in range(n)) + "\n")
    with open(out, "w") as f:
        f.writelines(lines)


if __name__ == "__main__":
    main()
