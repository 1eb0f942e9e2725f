"""The hmadem Python module for the scripts in this folder (issue 19: one reader of the output
contract, the formulas from the C++ that owns them). `load()` imports it from PYTHONPATH when it
is there, else from the newest build of this checkout that imports (build/<preset>/python, made
by building the hmadem_python_core target, which needs Debian's pybind11-dev). The module is built
for Debian's /usr/bin/python3 (with its numpy): run the scripts with it (their first line names
it)."""
import glob
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load():
    try:
        import hmadem
        return hmadem
    except ImportError:
        pass
    found = sorted(glob.glob(os.path.join(ROOT, "build", "*", "python", "hmadem", "_core*.so")),
                   key=os.path.getmtime)
    if not found:
        sys.exit("the hmadem Python module is not built: build the hmadem_python_core target "
                 "(cmake --build --preset release --target hmadem_python_core; needs pybind11-dev)"
                 " or put its folder on PYTHONPATH")
    # Newest first; a build whose module does not import here (a sanitizer build needs its runtime
    # preloaded) is passed over for the next one, and named if none imports.
    failures = []
    for module in reversed(found):
        folder = os.path.dirname(os.path.dirname(module))
        sys.path.insert(0, folder)
        try:
            import hmadem
            return hmadem
        except ImportError as error:
            sys.path.remove(folder)
            sys.modules.pop("hmadem", None)
            failures.append(f"{os.path.dirname(module)}: {error}")
    sys.exit("cannot import the hmadem Python module with " + sys.executable + " from any build "
             "of this checkout (" + "; ".join(failures) + "): run the script with "
             "/usr/bin/python3, the interpreter it is built for")
