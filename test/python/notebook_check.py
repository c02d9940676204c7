"""Executes examples/python/compare_planners.ipynb headless (nbclient) and fails on any cell error.

Run by CTest (python.notebook) with the build's package on PYTHONPATH; the executed copy is not
written back (the committed notebook stays without outputs).
"""
import os
import sys

import nbformat
from nbclient import NotebookClient

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
path = os.path.join(ROOT, "examples", "python", "compare_planners.ipynb")
# The kernel is this interpreter (Debian's python3, where the build's module and numpy live), not
# whichever python3 comes first on PATH.
os.environ["PATH"] = os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", "")
os.environ.pop("MPLBACKEND", None)  # the notebook picks its own (inline)
os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")
nb = nbformat.read(path, as_version=4)
client = NotebookClient(nb, timeout=600, kernel_name="python3",
                        resources={"metadata": {"path": os.path.dirname(path)}})
client.execute()
errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if o.output_type == "error"]
if errors:
    sys.exit(f"{path}: {errors[0].ename}: {errors[0].evalue}")
images = sum(1 for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
             if "image/png" in o.get("data", {}))
if images < 2:
    sys.exit(f"{path}: expected the two figures as PNG outputs, got {images}")
print(f"{path}: {len(nb.cells)} cells executed, {images} figures")
