#!/usr/bin/env python3
"""The "A real robot" study of docs/real-robot.md (docs/model.md §10), reproducible with one command:

    share/studies/plant_study.py build/app/wmr-tuner OUT_DIR

1. Tunes the six paper cases on the ideal plant (paper PSO preset, seed 1, each case on its own).
2. Evaluates those gains, not re-tuned, on the plant of share/plants/realistic.json with each effect
   alone and with all of them: MSE x, y, θ, diverged or not, the share of samples in saturation.
3. Tunes the six cases again on the realistic plant (same preset and seed) and evaluates those gains
   on the realistic and on the ideal plant.
Writes OUT_DIR/study.md (the tables) and OUT_DIR/study.json (every number), and prints the tables.
"""
import json
import pathlib
import subprocess
import sys

EFFECTS = [("ideal", None), ("model error", "robot"), ("friction", "friction"), ("disturbance", "disturbance"),
           ("actuator limits", "actuator"), ("sensing", "sensing"), ("all together", "all")]


def run(binary, args):
    result = subprocess.run([binary, "--headless", "--no-figures", *args], capture_output=True, text=True)
    if result.returncode not in (0, 1):  # 1: a case diverged, still a report
        sys.exit(f"wmr-tuner {' '.join(args)}: exit {result.returncode}: {result.stderr.strip()}")


def cases_of(report_dir):
    return json.loads((report_dir / "report.json").read_text())["cases"]


def evaluate(binary, scenario_files, plant_arg, out):
    run(binary, [*sum((["--scenario", str(f)] for f in scenario_files), []), "--plant", plant_arg, "--out", str(out)])
    return cases_of(out)


def row(case):
    ok = case["status"] == "ok"
    mse = case["mse"] if ok else None
    sat = case.get("saturation_fraction")
    return {"case": case["name"], "status": case["status"], "diverged_at_s": case["diverged_at_s"],
            "mse": mse, "saturation": sat}


def cell(value):
    return "–" if value is None else f"{value:.3e}"


def table(title, rows):
    lines = [f"**{title}**", "", "| case | MSE x [m²] | MSE y [m²] | MSE θ [rad²] | status | saturated |",
             "| --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        mse = r["mse"] or {}
        status = "ok" if r["status"] == "ok" else f"**diverged** at {r['diverged_at_s']:.1f} s"
        sat = "–" if r["saturation"] is None else f"{100 * r['saturation']:.1f} %"
        lines.append(f"| {r['case']} | {cell(mse.get('x'))} | {cell(mse.get('y'))} | {cell(mse.get('theta'))} | {status} | {sat} |")
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    binary, out = sys.argv[1], pathlib.Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    here = pathlib.Path(__file__).resolve().parent
    realistic = json.loads((here.parent / "plants" / "realistic.json").read_text())

    # 1. Tuned on the ideal plant; the scenarios as run carry the tuned gains.
    run(binary, ["--tune", "--preset", "paper", "--seed", "1", "--out", str(out / "tuned-ideal")])
    ideal_files = []
    for case in cases_of(out / "tuned-ideal"):
        # Beside the run's folder, not in it: a run's folder holds only that run (docs/file-formats.md, the output folder).
        f = out / "scenarios" / f"tuned-ideal-{case['name']}.json"
        f.parent.mkdir(exist_ok=True)
        f.write_text(json.dumps(case["scenario"], indent=2))
        ideal_files.append(f)

    results = {"ideal-gains": {}, "realistic-gains": {}}
    md = []
    for label, part in EFFECTS:
        if part is None:
            plant_arg = "ideal"
        elif part == "all":
            plant_arg = "realistic"
        else:
            f = out / f"plant-{part}.json"
            f.write_text(json.dumps({part: realistic[part], "seed": realistic.get("seed", 1)}, indent=2))
            plant_arg = str(f)
        rows = [row(c) for c in evaluate(binary, ideal_files, plant_arg, out / f"ideal-gains-{part or 'ideal'}")]
        results["ideal-gains"][label] = rows
        md.append(table(f"Gains tuned on the ideal plant, evaluated with {label}", rows))

    # 3. Tuned on the realistic plant.
    run(binary, ["--tune", "--preset", "paper", "--seed", "1", "--plant", "realistic", "--out", str(out / "tuned-realistic")])
    realistic_files = []
    for case in cases_of(out / "tuned-realistic"):
        f = out / "scenarios" / f"tuned-realistic-{case['name']}.json"
        f.write_text(json.dumps(case["scenario"], indent=2))
        realistic_files.append(f)
    for label, plant_arg in (("all together", "realistic"), ("ideal", "ideal")):
        rows = [row(c) for c in evaluate(binary, realistic_files, plant_arg, out / f"realistic-gains-{plant_arg}")]
        results["realistic-gains"][label] = rows
        md.append(table(f"Gains tuned on the realistic plant, evaluated with {label}", rows))
    gains = {c["name"]: c["gains"] for c in cases_of(out / "tuned-ideal")}
    gains_realistic = {c["name"]: c["gains"] for c in cases_of(out / "tuned-realistic")}
    results["gains"] = {"ideal": gains, "realistic": gains_realistic}
    md.append("**Tuned gains** (Kp, Ki, Kd, k1, k2, k3, k4)\n\n| case | on the ideal plant | on the realistic plant |\n| --- | --- | --- |\n" +
              "\n".join(f"| {n} | {', '.join(f'{gains[n][k]:.3g}' for k in ('Kp', 'Ki', 'Kd', 'k1', 'k2', 'k3', 'k4'))} | "
                        f"{', '.join(f'{gains_realistic[n][k]:.3g}' for k in ('Kp', 'Ki', 'Kd', 'k1', 'k2', 'k3', 'k4'))} |"
                        for n in gains) + "\n")
    (out / "study.json").write_text(json.dumps(results, indent=2))
    (out / "study.md").write_text("\n".join(md))
    print("\n".join(md))


if __name__ == "__main__":
    main()
