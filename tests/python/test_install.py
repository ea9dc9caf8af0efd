"""`cmake --install` puts the package where the interpreter looks below the prefix, and the
installed package finds its shipped files and works with nothing of the build or source tree
on its paths."""

import re
import subprocess
import sys
import textwrap

from conftest import BUILD


def test_the_installed_package_works_on_its_own(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", str(BUILD), "--prefix", str(prefix)], check=True,
                   capture_output=True)
    cache = (BUILD / "CMakeCache.txt").read_text()
    folder = re.search(r"^RELAYFLEET_PYTHON_DIR:STRING=(.*)$", cache, re.M).group(1)
    site = prefix / folder
    assert list((site / "relayfleet").glob("_relayfleet*.so"))
    script = textwrap.dedent("""\
        import relayfleet as rf
        print(rf.__file__)
        print(rf.share_dir())
        scenario = rf.load_world(rf.world_path("small-sparse")).sample(1)
        plan = rf.plan(scenario, "hungarian")
        print(plan.status, rf.check(plan, rf.simulate(scenario, plan)).passed)
        """)
    cwd = tmp_path / "elsewhere"
    cwd.mkdir()
    out = subprocess.run([sys.executable, "-c", script], cwd=cwd, capture_output=True, text=True,
                         env={"PATH": "/usr/bin:/bin", "HOME": str(tmp_path),
                              "PYTHONPATH": str(site)})
    assert out.returncode == 0, out.stderr
    where, share, outcome = out.stdout.splitlines()
    assert where.startswith(str(site))
    assert share == str(prefix / "share" / "relayfleet")
    assert outcome == "ok True"
