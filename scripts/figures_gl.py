"""The quick figures of GL against lavapipe on users' pairs: deterministic on one device, so
`figures.py check` holds every cell."""

import re

from figures_common import EXACT, device, halfway_json, pct, printed, table, test_output

# `check_pair`'s line for a pair that passed: its name, the precision it is held at, the
# largest difference of its paths, the bound and its notes.
PAIR = re.compile(r"(\S+): (highp|mediump), max (\d+) LSB \(bound (\d+)\), (\d+) notes")


def pairs():
    """The users' pairs of tests/pairs/: GL's drawing of the source against lavapipe's of the
    translation (crates/run/tests/run/pairs.rs); the test fails where a pair does."""
    command = "cargo test --test run pairs::every_pair"
    rows = [list(m.groups()) for m in map(PAIR.search, printed(test_output(command), PAIR.pattern))]
    rows.sort()
    precisions = {p: [r for r in rows if r[1] == p] for p in ("highp", "mediump")}
    summary = ", ".join(f"{len(rs)} {p} (max {max(int(r[2]) for r in rs)} LSB)" for p, rs in precisions.items() if rs)
    return {
        "pairs": (
            "Users' pairs (tests/pairs/), GL from the source against lavapipe from the translation",
            [command + " -- --nocapture"],
            device(gl=True),
            EXACT,
            f"{len(rows)} pairs: {summary}.\n\n"
            + table(["pair", "precision", "max LSB (both paths)", "bound", "notes"], [[f"`{r[0]}`"] + r[1:] for r in rows]),
        )
    }


TEXTURE_PAIR = "tests/pairs/mdn_texture.vert tests/pairs/mdn_texture.frag"


def texture_lod():
    """A 2D texture sampled with implicit level of detail on the sphere (the scene's default
    shape): GL and lavapipe choose different levels at the silhouette, which is why the
    textured pairs are drawn on a quad. --tolerance 255 so that the difference is a figure,
    not an exit status."""
    args = f"crosscheck {TEXTURE_PAIR} --json --tolerance 255"
    report = halfway_json(args)
    rows = []
    for p in report["paths"]:
        m = p["metrics"]
        rows.append([p["via"], m["pixels_compared"], f"{m['max_lsb']} LSB", pct(1 - m["share_within_1_lsb"]), pct(m["share_exact"])])
    return {
        "texture-lod": (
            f"Implicit level of detail on the sphere: GL against lavapipe, `mdn_texture`, {report['width']}×{report['height']}",
            [f"halfway {args}"],
            device(gl=True),
            EXACT,
            table(["path", "pixels", "max", "pixels past 1 LSB", "exact"], rows),
        )
    }
