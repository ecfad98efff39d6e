"""The build-time figures: the README's two commands, the build-script consumer's clean build
and CI, each timed in a fresh clone of the repository's committed HEAD (what a user gets:
uncommitted changes are not in it), with its own target folder. Timing figures: written,
never checked, and to be quoted only from a run on an idle machine."""

import os
import re
import resource
import shutil
import subprocess
import tempfile
import time

from figures_common import ROOT, TIMING, Failure, device, table

# The goals the guide states for each step, in seconds (docs/src/figures.md#build-time).
GOALS = {
    "command 1": 180,
    "command 1 + command 2": 480,
    "the consumer's clean build": 25,
    "CI (`.ci/run`)": 900,
}


def readme_commands():
    """The Quick start's two commands, as the README writes them (its `sh` block: every line
    that is not a comment), so that the figure times what the README says."""
    with open(os.path.join(ROOT, "README.md")) as f:
        text = f.read()
    m = re.search(r"^## Quick start\n.*?```sh\n(.*?)```", text, re.S | re.M)
    if not m:
        raise Failure("README.md has no ```sh block under '## Quick start'")
    commands = [l.strip() for l in m.group(1).splitlines() if l.strip() and not l.lstrip().startswith("#")]
    if len(commands) != 2:
        raise Failure(f"README.md's quick start has {len(commands)} commands, not 2: {commands}")
    return commands


def fresh_clone():
    """A clone of HEAD in a temporary folder, and the environment to build it in: no
    CARGO_TARGET_DIR (the clone builds into its own, empty target folder, as a user's would)."""
    work = tempfile.mkdtemp(prefix="figures-build.")
    clone = os.path.join(work, "fresh")
    p = subprocess.run(["git", "clone", "-q", ROOT, clone], capture_output=True, text=True)
    if p.returncode != 0:
        raise Failure(f"git clone of {ROOT} failed: {p.stderr.strip()}")
    env = {k: v for k, v in os.environ.items() if k not in ("CARGO_TARGET_DIR", "CARGO_BUILD_TARGET_DIR")}
    env["XDG_RUNTIME_DIR"] = env.get("XDG_RUNTIME_DIR") or tempfile.mkdtemp()
    return work, clone, env


def timed(command, cwd, env):
    """Runs a shell command to its end: (wall seconds, user CPU seconds of it and everything
    it waited for), or a Failure with its output's tail."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    start = time.monotonic()
    p = subprocess.run(["bash", "-c", command], cwd=cwd, env=env, capture_output=True, text=True)
    wall = time.monotonic() - start
    user = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before
    if p.returncode != 0:
        tail = "\n".join((p.stderr + p.stdout).strip().splitlines()[-15:])
        raise Failure(f"`{command}` exited {p.returncode} in the fresh clone:\n{tail}")
    return wall, user


def minutes(seconds):
    m, s = divmod(round(seconds), 60)
    if not m:
        return f"{seconds:.1f} s"
    return f"{m} min {s} s" if s else f"{m} min"


def verdict(step, wall):
    goal = GOALS[step]
    return f"≤ {minutes(goal)}: {'met' if wall <= goal else 'not met'}"


def figure(name, title, commands, rows):
    return {
        name: (
            title,
            commands,
            device(),
            TIMING + "; one run, in a fresh clone of HEAD with an empty target folder",
            table(["step", "wall", "user CPU", "goal (wall)"], rows),
        )
    }


def build_times():
    """README command 1, then command 2 after it, then the consumer's clean build, in one
    fresh clone (command 2 shares command 1's build, as the README says)."""
    one, two = readme_commands()
    consumer = "rm -rf tests/consumer/target && cargo build --manifest-path tests/consumer/Cargo.toml"
    work, clone, env = fresh_clone()
    try:
        t1 = timed(one, clone, env)
        t2 = timed(two, clone, env)
        tc = timed(consumer, clone, env)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    rows = [
        ["command 1", minutes(t1[0]), minutes(t1[1]), verdict("command 1", t1[0])],
        ["command 2, after command 1", minutes(t2[0]), minutes(t2[1]), "—"],
        ["command 1 + command 2", minutes(t1[0] + t2[0]), minutes(t1[1] + t2[1]), verdict("command 1 + command 2", t1[0] + t2[0])],
        ["the consumer's clean build", minutes(tc[0]), minutes(tc[1]), verdict("the consumer's clean build", tc[0])],
    ]
    return figure(
        "build-times",
        "The README's two commands and the build-script consumer's clean build, from a fresh clone",
        ["git clone . DIR  # HEAD; no CARGO_TARGET_DIR; then in DIR, one after the other:", f"{one}  # command 1", f"{two}  # command 2", f"{consumer}  # the consumer"],
        rows,
    )


def ci_time():
    """`.ci/run` from a fresh clone, as CI runs it (set-up, lints, docs, every test, the
    quick figures, the consumer)."""
    command = "CI=true bash .ci/run"
    work, clone, env = fresh_clone()
    try:
        wall, user = timed(command, clone, env)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return figure(
        "ci-time",
        "CI (`.ci/run`) from a fresh clone",
        ["git clone . DIR  # HEAD; no CARGO_TARGET_DIR; then in DIR:", command],
        [["CI (`.ci/run`)", minutes(wall), minutes(user), verdict("CI (`.ci/run`)", wall)]],
    )
