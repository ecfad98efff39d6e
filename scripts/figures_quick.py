"""The quick figures: deterministic on one device, so `figures.py check` holds every cell."""

import json
import os
import re
import shutil
import tempfile

from figures_common import (
    EXACT,
    Failure,
    device,
    halfway,
    halfway_json,
    marked,
    pct,
    printed,
    run,
    sci,
    table,
    test_output,
)

def accuracy():
    rows = []
    commands = []
    for shader, via in [
        ("blinn_phong", "naga"),
        ("blinn_phong", "glslang"),
        ("blinn_phong_gouraud", "naga"),
        ("blinn_phong_gouraud", "glslang"),
        ("hlsl", "glslang"),
    ]:
        args = f"render --shader {shader} --via {via} --compare --json"
        commands.append(f"halfway {args}")
        a = halfway_json(args)["accuracy"]
        i, f, an = a["identical"], a["identical_f32"], a["analytic"]
        rows.append(
            [
                shader,
                via,
                i["pixels_compared"],
                f"{pct(i['share_within_1_lsb'])} / {pct(i['share_exact'])} / {i['max_lsb']} LSB",
                sci(f["max_abs"]),
                f"{f['nan_count']}/{f['inf_count']}",
                an["pixels_compared"],
                f"{pct(an['share_within_1_lsb'])} / {an['max_lsb']} LSB",
            ]
        )
    header = [
        "program",
        "path",
        "pixels",
        "identical inputs, UNORM8: within 1 LSB / exact / max",
        "RGBA32F max abs error",
        "RGBA32F NaN/Inf",
        "analytic pixels",
        "analytic sphere: within 1 LSB / max",
    ]
    return {
        "accuracy": (
            "Accuracy on lavapipe against the f64 reference, canonical scene, 256×256",
            commands,
            device(),
            EXACT,
            table(header, rows),
        )
    }


def gl_canonical():
    rows = []
    commands = []
    for shader in ["blinn_phong", "blinn_phong_gouraud", "hlsl"]:
        args = f"render --backend gl --shader {shader} --json"
        commands.append(f"halfway {args}")
        for r in halfway_json(args)["gl"]["rows"]:
            ref, lava = r["vs_reference"], r["vs_lavapipe"]
            rows.append(
                [
                    shader,
                    r["source"],
                    f"{pct(ref['share_within_1_lsb'])} / {ref['max_lsb']} LSB",
                    f"{pct(lava['share_within_1_lsb'])} / {lava['max_lsb']} LSB",
                ]
            )
    header = [
        "program",
        "GL draws",
        "vs f64 (identical inputs): within 1 LSB / max",
        "vs lavapipe: within 1 LSB / max",
    ]
    return {
        "gl-canonical": (
            "Mesa's GL drawing the canonical programs, canonical scene, 256×256",
            commands,
            device(gl=True),
            EXACT,
            table(header, rows),
        )
    }


def f16_gpu():
    rows = []
    commands = []
    for variant in ["f16", "f16+stable", "f16+fp16_safe"]:
        args = f"render --variant {variant} --compare --json"
        commands.append(f"halfway {args}")
        a = halfway_json(args)["accuracy"]
        i, f = a["identical"], a["identical_f32"]
        rows.append(
            [
                f"`{variant}`",
                i["max_lsb"],
                pct(i["share_exact"]),
                pct(i["share_within_1_lsb"]),
                f"{f['nan_count']}/{f['inf_count']}",
            ]
        )
    header = ["computed in f16 on lavapipe", "max LSB", "exact", "within 1 LSB", "RGBA32F NaN/Inf"]
    return {
        "f16-gpu": (
            "f16 arithmetic on lavapipe against each program's own f64 model, 256×256, identical inputs",
            commands,
            device(),
            EXACT,
            table(header, rows),
        )
    }


def stress_totals(out):
    """The stress totals of both programs, and the error maps of the GLSL program's variants."""
    maps = os.path.join(out, "stress-maps")
    work = tempfile.mkdtemp()
    commands = [
        "halfway stress --variant canonical --variant stable --variant fp16_safe --out DIR",
        "halfway stress --program hlsl --json",
    ]
    halfway(f"stress --variant canonical --variant stable --variant fp16_safe --out {work}")
    with open(os.path.join(work, "stress.json")) as f:
        glsl = json.load(f)
    hlsl = halfway_json("stress --program hlsl --json")
    os.makedirs(maps, exist_ok=True)
    pngs = sorted(p for p in os.listdir(work) if p.endswith(".png"))
    if len(pngs) != 12:
        raise Failure(f"stress --out wrote {len(pngs)} error maps, not 12: {pngs}")
    for p in pngs:
        shutil.copy(os.path.join(work, p), os.path.join(maps, p))
    shutil.rmtree(work)
    rows = []
    records = set()
    for program, report in [("blinn_phong", glsl), ("hlsl", hlsl)]:
        records.add(report["records"])
        for v in report["variants"]:
            t = v["total"]
            c = [f"{m['nan']}/{m['inf']}" for m in t["counts"]]
            rows.append([program, v["variant"], *c, t["max_lsb"][0]])
    header = [
        "program",
        "variant",
        "GPU NaN/Inf",
        "f64 NaN/Inf",
        "f32 NaN/Inf",
        "f16 NaN/Inf",
        "GPU max LSB vs f64",
    ]
    return {
        "stress-totals": (
            f"NaN, Inf and error on the stress domain ({', '.join(map(str, sorted(records)))} records per variant)",
            commands,
            device(),
            EXACT,
            table(header, rows),
        )
    }


def reference_precision():
    command = "cargo test --test run precision_on_canonical_scene"
    lines = printed(test_output(command), r"(f32|f16) max abs")
    rows = []
    for line in lines:
        m = re.match(r"(\w+): (f32|f16) max abs ([0-9.e+-]+), 8-bit codes differ ([0-9.]+) %", line)
        if not m:
            raise Failure(f"cannot read {line!r}")
        rows.append([m.group(1), m.group(2), m.group(3), f"{m.group(4)}%"])
    header = ["program", "arithmetic", "max abs error against f64", "pixels whose 8-bit code changes"]
    return {
        "reference-precision": (
            "f32 and f16 arithmetic in the reference against f64, canonical scene",
            [command + " -- --nocapture"],
            "the f64/f32/f16 reference on the CPU: " + device(),
            EXACT,
            table(header, rows),
        )
    }


def sweep_value(text, key):
    m = re.search(key + r": (None|Some\(([0-9.e+-]+)\))", text)
    if not m:
        raise Failure(f"no {key} in {text!r}")
    if m.group(1) == "None":
        return "none to 6e4"
    v = float(m.group(2))
    return f"{v:,.0f}" if v >= 1000 else f"{v:.3g}"


def f16_model():
    command = "cargo test --test cli f16_"
    out = test_output(command)
    scene = printed(out, r"f16 against f64 on the canonical scene")[0]
    codes = dict(re.findall(r"(\w+) (\d+) LSB", scene.split(":", 1)[1]))
    variants = ["canonical", "stable", "fp16_safe"]
    sweeps = {}
    for line in printed(out, r"^f16 sweep, "):
        m = re.match(r"f16 sweep, (\w+), power ([0-9.]+): (.*)", line)
        sweeps[(m.group(1), float(m.group(2)))] = m.group(3)
    lobes = {}
    for line in printed(out, r"^f16 highlight error, "):
        m = re.match(r"f16 highlight error, shininess ([0-9.]+): (.*)", line)
        lobes[float(m.group(1))] = dict(re.findall(r"(\w+) ([0-9.e+-]+)", m.group(2)))
    rows = [["canonical scene: largest 8-bit code difference from f64 (goal ≤ 2)"] + [codes[v] for v in variants]]
    for power in [40.0, 65504.0]:
        for key, words in [("first_near_failure", "coming in from 1 unit"), ("first_far_failure", "going out")]:
            rows.append(
                [f"light sweep, power {power:g}: first failure {words}"]
                + [sweep_value(sweeps[(v, power)], key) for v in variants]
            )
    shin = sorted(lobes)
    rows.append(
        ["highlight (N·H)^s, largest error, s = " + " / ".join(f"{s:g}" for s in shin)]
        + [" / ".join(lobes[s][v] for s in shin) for v in variants]
    )
    return {
        "f16-model": (
            "The reference's f16 model against f64: canonical scene, light sweep, highlight",
            [command + " -- --nocapture"],
            "the reference's f16 model on the CPU: " + device(),
            EXACT,
            table(["f16 model"] + variants, rows),
        )
    }


def f16_render():
    command = "cargo test --test cli f16_render"
    line = printed(test_output(command), r"^f16 program on lavapipe")[0]
    return {
        "f16-render": (
            "The f16 program on lavapipe against the reference in f16, f32 and f64, 128×128, identical inputs",
            [command + " -- --nocapture"],
            device(),
            EXACT,
            "```text\n" + line + "\n```",
        )
    }


def exponent(out):
    command = "cargo test --test run exponent_table"
    lines = printed(test_output(command), r"^\|")
    png = os.path.join(out, "exponent.png")
    plot = f"cargo run -q --example exponent_plot -- {png}"
    run(plot)
    return {
        "exponent": (
            "The fitted Phong-to-Blinn exponent against 4α and the optimum",
            [command + " -- --nocapture", "cargo run --example exponent_plot -- docs/src/pictures/exponent.png"],
            "f64 arithmetic on the CPU: " + device(),
            EXACT,
            "\n".join(lines),
        )
    }


def hlsl_corpus_repo():
    command = "cargo test --test core hlsl_corpus"
    line = printed(test_output(command), r"^valid WGSL: halfway")[0]
    m = re.match(r"valid WGSL: halfway (\d+)/(\d+), glslangValidator -Od \+ naga (\d+)/(\d+)", line)
    if not m:
        raise Failure(f"cannot read {line!r}")
    rows = [
        ["halfway (legalised)", f"{m.group(1)} / {m.group(2)}"],
        ["`glslangValidator -D -V -Od` + naga", f"{m.group(3)} / {m.group(4)}"],
    ]
    return {
        "hlsl-corpus-repo": (
            "The HLSL corpus of the repository (tests/hlsl/) to valid WGSL",
            [command + " -- --nocapture"],
            "naga and glslang on the CPU: " + device(),
            EXACT,
            table(["", "valid WGSL"], rows),
        )
    }


def specialize_counts():
    command = "cargo run -q --example specialize_savings -- --frames 0 tests/scenes/*.toml"
    lines = printed(run(command), r"^\|")
    return {
        "specialize-counts": (
            "What specialisation saves in code: every scene of tests/scenes/, generic → specialised",
            [command],
            "naga, halfway's passes and spirv-opt on the CPU: " + device(),
            EXACT,
            "\n".join(lines),
        )
    }


def gl_constructs():
    """The construct table: each test of `crates/run/tests/run/gl.rs` that cross-checks a
    construct prints its row (`construct_row`); sorted by the test's name."""
    # One test at a time: the tests' lines go to stderr in pieces, and another test's
    # `test … ok` line on stdout can land between two of them, which loses a row.
    command = "cargo test --test run gl::"
    output = test_output(command, "--test-threads=1")
    rows = []
    for line in marked(output, "gl construct: "):
        construct, test, size, tolerance, *paths = [c.strip() for c in line.split(" | ")]
        cells = {}
        for p in paths:
            m = re.fullmatch(r"(\w+) (\d+) LSB ([0-9.]+)%", p)
            if not m:
                raise Failure(f"cannot read the path {p!r} of {line!r}")
            cells[m.group(1)] = f"{m.group(2)} LSB / {m.group(3)}%"
        if set(cells) != {"naga", "glslang"}:
            raise Failure(f"{test} drew through {sorted(cells)}, not naga and glslang (build with the workspace's features)")
        rows.append([construct, f"`{test}`", size, tolerance, cells["naga"], cells["glslang"]])
    rows.sort(key=lambda r: r[1].strip("`"))
    header = [
        "construct",
        "test",
        "image",
        "held to",
        "naga: max / within 1 LSB",
        "glslang: max / within 1 LSB",
    ]
    return {
        "gl-constructs": (
            "Each legacy construct drawn by Mesa's GL from its original and by lavapipe from halfway's translation",
            [command + " -- --nocapture --test-threads=1"],
            device(gl=True),
            EXACT,
            table(header, rows),
        ),
        "gl-analytic": gl_analytic(output, command),
    }


# `assert_gl_row_near_the_analytic_truth`'s line: the program, the row's source, and GL's
# image against the analytic ray cast away from silhouettes. Several tests check the same row,
# so a row can be printed more than once.
ANALYTIC = re.compile(r"\b([A-Z]\w*) (original|glsl [^:]+): analytic ([0-9.]+) within 1 LSB, max (\d+) LSB, ([0-9.]+) dB")


def gl_analytic(output, command):
    """Each GL row of the canonical programs against the analytic truth (128×128), from the
    same run as the construct table."""
    found = sorted({m.groups() for m in ANALYTIC.finditer(output)})
    if not found:
        raise Failure(f"`{command}` printed no analytic line")
    # The test prints the share to 4 places: 2 in percent, no more.
    rows = [[program, source, f"{100 * float(share):.2f}%", f"{lsb} LSB", f"{db} dB"] for program, source, share, lsb, db in found]
    return (
        "Mesa's GL drawing the canonical programs against the analytic ray cast, 128×128, away from silhouettes",
        [command + " -- --nocapture --test-threads=1"],
        device(gl=True),
        EXACT,
        table(["program", "GL draws", "within 1 LSB", "max", "PSNR"], rows),
    )


def specialize_matrix():
    """The scene matrix of `crates/cli/tests/cli/specialize_matrix.rs`, one row per scene."""
    command = "cargo test --test cli specialised_pairs_draw_the_generic_image"
    rows = [[c.strip() for c in line.split(" | ")] for line in marked(test_output(command), "specialise matrix: ")]
    header = [
        "scene",
        "covered pixels",
        "generic vs specialised, UNORM8: max / identical",
        "RGBA32F max abs difference",
        "specialised vs f64 (identical inputs): within 1 LSB / exact / max",
        "specialised vs the analytic ray cast (interior): within 1 LSB / max / PSNR",
    ]
    if any(len(r) != len(header) for r in rows):
        raise Failure(f"a matrix line has not {len(header)} cells: {rows}")
    return {
        "specialize-matrix": (
            "The scene matrix: every scene of tests/scenes/, generic against specialised pair on lavapipe, 64×64",
            [command + " -- --nocapture"],
            device(),
            EXACT,
            table(header, rows),
        )
    }


TEXT_FUZZ = re.compile(
    r"(\d+) mutants of (\d+) seeds, seed (0x[0-9a-f]+): (\d+) reached a back end with every output valid, "
    r"(\d+) refused without a caught panic, (\d+) findings"
)
SPIRV_FUZZ = re.compile(r"(\d+) SPIR-V mutants of (\d+) seeds, seed (0x[0-9a-f]+): (\d+) reached a back end, (\d+) findings")
FUZZ_HEADER = ["fuzzer", "seed", "mutants", "seed inputs", "reached a back end, every output valid", "refused cleanly", "findings"]


def fuzz_rows(output):
    """The fuzzers' summary lines as rows (a run of 0 mutants, the verdict's own test, left out)."""
    rows = []
    for m in TEXT_FUZZ.finditer(output):
        cases, seeds, seed, reached, refused, findings = m.groups()
        if cases != "0":
            rows.append(["text (`fuzz.rs`)", seed, cases, seeds, reached, refused, findings])
    for m in SPIRV_FUZZ.finditer(output):
        cases, seeds, seed, reached, findings = m.groups()
        # A mutant that is no finding either reached the back ends or was refused cleanly.
        refused = str(int(cases) - int(reached)) if findings == "0" else "—"
        rows.append(["SPIR-V words (`fuzz_spirv.rs`)", seed, cases, seeds, reached, refused, findings])
    if not rows:
        raise Failure("no fuzzer printed its summary line")
    return rows


def fuzz():
    """The fuzzers' runs as `cargo test` runs them: a fixed budget and seed each, so
    deterministic."""
    command = "cargo test --test cli fuzz"
    return {
        "fuzz": (
            "The fuzzers' default runs (what `cargo test` runs)",
            [command + " -- --nocapture"],
            "halfway's front and back ends, spirv-val, naga, glslangValidator on the CPU: " + device(),
            EXACT,
            table(FUZZ_HEADER, fuzz_rows(test_output(command))),
        )
    }
