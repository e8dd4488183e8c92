"""matplotlib with the Agg backend for the plot scripts in this directory.

The tools run plain `python3`, which may be a non-Debian interpreter (pyenv) without
matplotlib: then the calling script is re-executed once with Debian's own python3.
"""

import os
import sys


def pyplot(script, needs="python3-matplotlib"):
    """Returns matplotlib.pyplot (Agg); exits naming `script` and the Debian package if absent."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        return plt
    except ImportError as exc:
        debian_python = "/usr/bin/python3"
        if (os.environ.get("STRIDER_PLOT_REEXEC") != "1" and os.path.exists(debian_python)
                and os.path.realpath(sys.executable) != os.path.realpath(debian_python)):
            os.environ["STRIDER_PLOT_REEXEC"] = "1"
            os.execv(debian_python, [debian_python] + sys.argv)
        sys.exit(f"{script}: {exc}; install Debian's {needs} (scripts/install-deps)")
