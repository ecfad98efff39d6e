"""What the figures jobs share: the paths, running a command, the device in words, tables."""

import json
import os
import platform
import re
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIGURES = os.path.join(ROOT, "docs", "figures")
# The pictures live in the book's own folder: mdBook copies every file of `src` that is not
# Markdown into the book, and nothing from outside it.
PICTURE_DIR = os.path.join(ROOT, "docs", "src", "pictures")
HALFWAY = os.environ.get("HALFWAY", os.path.join(ROOT, "target", "debug", "halfway"))
DOCS = [os.path.join(ROOT, "README.md")] + sorted(
    os.path.join(ROOT, "docs", "src", f)
    for f in os.listdir(os.path.join(ROOT, "docs", "src"))
    if f.endswith(".md")
)
# Where the corpora are expected (docs/figures/corpus/README.md says what each one is).
ESSL_CORPUS = os.environ.get("HALFWAY_ESSL_CORPUS", "/work/corpus/essl")
HLSL_CORPUS = os.environ.get("HALFWAY_HLSL_CORPUS", "/work/corpus/hlsl")

TABLE_START, TABLE_END = "<!-- table -->", "<!-- end table -->"
FIGURE_BLOCK = re.compile(
    r"(<!-- figure: ([A-Za-z0-9_.-]+) -->\n)(.*?)(<!-- end figure -->)", re.S
)
EXACT = "none: deterministic on one device, every cell must match"
TIMING = (
    "timing: GPU or wall time on a shared machine varies by tens of percent between runs; "
    "rerun on an idle machine before quoting a time (not checked)"
)


class Failure(Exception):
    """A figure that cannot be made or does not hold: the message says which and why."""


def run(command, cwd=ROOT, env=None):
    """Runs a shell command; its stdout, or a Failure with its stderr's tail."""
    full_env = dict(os.environ, XDG_RUNTIME_DIR=os.environ.get("XDG_RUNTIME_DIR", tempfile.gettempdir()))
    full_env.update(env or {})
    p = subprocess.run(command, shell=True, cwd=cwd, env=full_env, capture_output=True, text=True)
    if p.returncode != 0:
        tail = "\n".join((p.stderr or p.stdout).strip().splitlines()[-15:])
        raise Failure(f"`{command}` exited {p.returncode}:\n{tail}")
    return p.stdout


def halfway(args):
    return run(f"{HALFWAY} {args}")


def halfway_json(args):
    return json.loads(halfway(args))


# ---------------------------------------------------------------- the device


_device = {}


def device(gl=False):
    """The machine in words: Vulkan device and driver, GL renderer where asked, CPUs, kernel."""
    if "vk" not in _device:
        summary = run("vulkaninfo --summary 2>/dev/null || true")
        name = re.search(r"deviceName\s*=\s*(.*)", summary)
        driver = re.search(r"driverInfo\s*=\s*(.*)", summary)
        cpu = ""
        try:
            with open("/proc/cpuinfo") as f:
                m = re.search(r"model name\s*:\s*(.*)", f.read())
                cpu = m.group(1).strip() if m else ""
        except OSError:
            pass
        _device["vk"] = "Vulkan {} ({}); {} CPUs{}; {}".format(
            name.group(1).strip() if name else "unknown device",
            driver.group(1).strip() if driver else "unknown driver",
            os.cpu_count(),
            f" ({cpu})" if cpu else "",
            " ".join(platform.uname()[i] for i in (0, 2, 4)),
        )
    if gl and "gl" not in _device:
        report = halfway_json("render --backend gl --shader blinn_phong --json")
        _device["gl"] = f"GL_RENDERER {report['gl']['renderer']} ({report['gl']['version']})"
    return _device["vk"] + (f"; {_device['gl']}" if gl else "")


# ---------------------------------------------------------------- formatting


def pct(share):
    return f"{100 * share:.3f}%"


def sci(x):
    m, e = f"{x:.2e}".split("e")
    return f"{m}e{int(e)}"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def printed(output, pattern):
    """The lines of a test's output that match `pattern`, in order; a Failure if none does."""
    lines = [l.strip() for l in output.splitlines() if re.search(pattern, l)]
    if not lines:
        raise Failure(f"no line of the command's output matches {pattern!r}")
    return lines


def marked(output, marker):
    """What follows `marker` on each line of a test's output that holds it, in order; a
    Failure if none does. Where the marker starts is not asked: libtest's own output may
    share a line with a test's, before it."""
    return [l[l.index(marker) + len(marker) :] for l in printed(output, re.escape(marker))]


def test_output(command, test_args=""):
    """A test run with --nocapture (and `test_args` for libtest): stdout and stderr together
    (tests print to either). The commands name no package (`cargo test --test run`, not `-p
    halfway-run`), so that they build with the workspace's features and reuse what `cargo
    test` built."""
    return run(f"{command} -- --nocapture {test_args} 2>&1")
