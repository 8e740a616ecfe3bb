"""What one core of this machine does per element (the limits of benchmarks/README.md).

    python benchmarks/machine.py [--json]

Compiles ``machine.c`` with the kernels' flags (setup.py) and ``-march=native``, runs it
and prints, per element on one core, the throughput of a fused multiply-add, a division, a
square root and libmvec's vector tan, atan2, acos and cos, and the memory write rates
(fresh and warm memory, regular and non-temporal stores), with the CPU's name and vector
extensions. Not part of ``make bench`` (it needs gcc; 5-10 s); the README's limit
estimates quote its output on the machine they were measured on.
"""

from __future__ import annotations

import ast
import json
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent


def kernel_flags():
    """The kernels' compile flags, read from setup.py (their one home; importing it would
    run setup())."""
    tree = ast.parse((HERE.parent / "setup.py").read_text())
    for node in tree.body:
        if isinstance(node, ast.Assign) and [t.id for t in node.targets] == ["FLAGS"]:
            return list(ast.literal_eval(node.value))
    raise LookupError("setup.py defines no FLAGS")


def cpu():
    """The CPU's model name and the vector extensions the kernels' clones choose from."""
    name, flags = platform.processor() or "unknown", set()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "model name":
                name = value.strip()
            elif key.strip() == "flags":
                flags = set(value.split())
    except OSError:
        pass
    return {"model": name, "avx2": "avx2" in flags, "avx512f": "avx512f" in flags}


def measure():
    """{name: value} of machine.c's output, plus the CPU."""
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "machine"
        subprocess.run(["gcc", *kernel_flags(), "-march=native", str(HERE / "machine.c"), "-o",
                        str(exe), "-lm"], check=True)
        out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    values = {k: float(v) for k, v in (line.split() for line in out.splitlines())}
    return {"cpu": cpu(), **values}


def main():
    result = measure()
    if "--json" in sys.argv[1:]:
        print(json.dumps(result, indent=2))
        return
    c = result.pop("cpu")
    print(f"{c['model']}: AVX2 {c['avx2']}, AVX-512 {c['avx512f']} (one core)")
    for key, value in result.items():
        unit = "GB/s" if key.endswith("GBps") else "ns per element"
        print(f"  {key.rsplit('_', 1)[0]:<14} {value:8.3f} {unit}")


if __name__ == "__main__":
    main()
