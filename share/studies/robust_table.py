#!/usr/bin/env python3
"""The robust-tuning tables of docs/uncertainty.md from a --robust run's robust.json.

Usage: share/studies/robust_table.py OUT/robust.json

For each case and each gain set (tuned on the nominal robot, tuned robustly): the fresh
population's divergence rate and p95 MSE per channel, and the MSE on the nominal robot. A score
over a population with no run left, or of a diverged nominal run, prints as "diverged".
"""
import json
import sys


def sci(v):
    return "diverged" if v is None else f"{v:.3e}"


def main():
    data = json.load(open(sys.argv[1]))
    print("| case | tuned on | diverged (of N) | p95 MSE x | p95 MSE y | p95 MSE θ | nominal MSE x | nominal MSE y | nominal MSE θ |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for case in data["cases"]:
        for label, key in (("nominal robot", "nominal_tuned"), ("sampled robots", "robust_tuned")):
            c = case[key]
            scores = c["scores"]
            p95 = [None if scores[k] is None else scores[k]["p95"] for k in ("mse_x", "mse_y", "mse_theta")]
            n = c["nominal"]
            print(f"| {case['name']} | {label} | {100 * c['divergence_rate']:.1f} % ({c['diverged']} of {c['samples']}) | "
                  + " | ".join(sci(v) for v in p95) + " | "
                  + " | ".join(sci(n[k]) for k in ("mse_x", "mse_y", "mse_theta")) + " |")
    print()
    print("| case | nominal-tuned gains (Kp, Ki, Kd, k1, k2, k3, k4) | robust-tuned gains |")
    print("| --- | --- | --- |")
    order = ("Kp", "Ki", "Kd", "k1", "k2", "k3", "k4")
    for case in data["cases"]:
        g = [", ".join(f"{case[k]['gains'][p]:.4g}" for p in order) for k in ("nominal_tuned", "robust_tuned")]
        print(f"| {case['name']} | {g[0]} | {g[1]} |")


if __name__ == "__main__":
    main()
