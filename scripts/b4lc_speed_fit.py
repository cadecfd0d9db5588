#!/usr/bin/env python3
"""Issue 16, result 2: a linear least-squares fit of each motor-pattern parameter against the
commanded speed, over the per-speed PSO set-files (scripts/b4lc_speeds.sh) or the stages of
the continuation (scripts/b4lc_speed_steps.sh, docs/b4lc/steps/v<v>.yaml).

    python3 scripts/b4lc_speed_fit.py docs/b4lc/speeds_v*.yaml          # the fit table
    python3 scripts/b4lc_speed_fit.py --yaml docs/b4lc/speeds_v*.yaml   # network params, p(v_cmd)

The speed of a file is the v in its name (speeds_v<v>.yaml, v<v>.yaml). For each parameter p:
p(v) = a + b·v minimising Σ(p_i − a − b·v_i)², R² = 1 − SS_res/SS_tot. stdlib only."""
import re
import sys


def read_set(path):
    values = {}
    for line in open(path, encoding="utf-8"):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        name, value = (s.strip() for s in line.split(":", 1))
        m = re.fullmatch(r"([-+0-9.eE]+)\s*(.*)", value)
        values[name] = (float(m.group(1)), m.group(2))
    return values


def fit(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    b = sxy / sxx
    a = my - b * mx
    ss_res = sum((y - a - b * x) ** 2 for x, y in zip(xs, ys))
    ss_tot = sum((y - my) ** 2 for y in ys)
    r2 = 1.0 - ss_res / ss_tot if ss_tot > 0 else 1.0
    return a, b, r2


def main(argv):
    as_yaml = "--yaml" in argv
    files = [f for f in argv if f != "--yaml"]
    runs = []
    for f in files:
        m = re.search(r"(?:^|[_/])v([0-9.]+)\.yaml$", f)
        if not m:
            sys.exit(f"{f}: no speed in the name (speeds_v<v>.yaml or v<v>.yaml)")
        runs.append((float(m.group(1)), read_set(f)))
    runs.sort(key=lambda run: run[0])  # by speed: two points at one speed must not compare their dicts
    xs = [v for v, _ in runs]
    # the gait's parameters; the push-recovery weights are only switched off in these files
    # (and the speed command a continuation stage, docs/b4lc/steps, carries itself)
    names = [n for n in runs[0][1]
             if not n.startswith("push_recovery.") and n != "brain.v_cmd.value"]
    if not as_yaml:
        print("| parameter | " + " | ".join(f"v {v:g}" for v in xs)
              + " | intercept a | slope b (per m/s) | R² |")
        print("|---" * (len(xs) + 4) + "|")
    for name in names:
        ys = [r[name][0] for _, r in runs]
        unit = runs[0][1][name][1]
        a, b, r2 = fit(xs, ys)
        if as_yaml:
            sign = "-" if b < 0 else "+"
            print(f'  {name}: "{a:.5g} {unit} {sign} {abs(b):.5g} {unit} * $v_cmd"'
                  f"   # least-squares fit over v_cmd {', '.join(f'{v:g}' for v in xs)}: R² {r2:.2f}")
        else:
            print(f"| `{name}` ({unit}) | " + " | ".join(f"{y:.4g}" for y in ys)
                  + f" | {a:.4g} | {b:+.4g} | {r2:.2f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
