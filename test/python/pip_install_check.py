"""The README's install, as a new user runs it: a venv (with the Debian packages visible), then
`pip install --no-build-isolation .` from the checkout, then `import swarmform` from another folder
running the paper scenario. SWARMFORM_BUILD_DIR points pip at this build tree, so the libraries are
not compiled a second time (setup.py). Prints how long the install took.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
build = os.path.abspath(sys.argv[1])
venv = os.path.join(build, "python_venv")
shutil.rmtree(venv, ignore_errors=True)
subprocess.check_call(["/usr/bin/python3", "-m", "venv", "--system-site-packages", venv])
py = os.path.join(venv, "bin", "python")
env = dict(os.environ, SWARMFORM_BUILD_DIR=build, SWARMFORM_BUILD_JOBS="2", PIP_NO_INDEX="1")
env.pop("PYTHONPATH", None)
t0 = time.perf_counter()
subprocess.check_call([py, "-m", "pip", "install", "--no-build-isolation", "-q", "."], cwd=ROOT, env=env)
print(f"pip install: {time.perf_counter() - t0:.1f} s")
elsewhere = tempfile.mkdtemp()
scenario = os.path.join(ROOT, "data", "scenarios", "paper.yaml")
out = subprocess.run([py, "-c", "import swarmform; print(swarmform.__file__); "
                      f"print(swarmform.run(swarmform.Scenario.load({scenario!r}), seed=1).summary['final'])"],
                     cwd=elsewhere, env=env, capture_output=True, text=True)
print(out.stdout, out.stderr)
if out.returncode != 0 or "'entering': 1.0" not in out.stdout or venv not in out.stdout:
    sys.exit("the installed package did not run the paper scenario from another folder")
shutil.rmtree(venv)
