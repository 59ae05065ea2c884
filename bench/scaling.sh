#!/usr/bin/env bash
# Regenerates bench/results/scaling/: how a solve's cost grows with the task's length.
# chainN for N = 10 ... 1000 (the work is about 270 control steps per location), a few
# family instances, and the paper's 2-DOF task on Bullet beside the raw Bullet cost of
# the physics steps it executed (BM_RawBulletStep of anticipate_microbench, same build).
# Reports wall seconds per control step (the solve's wall as `solve` reports it: route
# check, learning, execution and trace) and the growth exponents fitted over N.
#   bench/scaling.sh                      (writes bench/results/scaling/)
#   CHAINS="10 30 100" REPEATS=1 OUT=/tmp/scaling bench/scaling.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${ANTICIPATE:-build/app/anticipate}
micro=${MICROBENCH:-build/bench/anticipate_microbench}
out=${OUT:-bench/results/scaling}
chains=${CHAINS:-10 30 100 300 1000}
repeats=${REPEATS:-3}  # the fastest of this many runs counts (a shared machine)
families=${FAMILIES:-arm3dof:test:0 carriage1dof:test:0 physics2dof:test:0 relocate2dof:test:0 two_balls2dof:test:0}
mkdir -p "$out"
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
csv="$out/scaling.csv"
echo "kind,scene,backend,config,seed,solved,iterations,sim_steps,physics_steps,wall_seconds,us_per_step,trace_hash" > "$csv"

# One solve, the fastest of $repeats; appends a CSV row.
run() {
  local kind=$1 scene=$2 backend=$3 config=$4 seed=$5 best=""
  for _ in $(seq "$repeats"); do
    rm -rf "$work/run"
    # A scene without a physics world cannot run on Bullet: no row.
    "$bin" solve "$scene" --backend "$backend" --config "$config" --seed "$seed" -q --out "$work/run" > /dev/null 2>&1 || true
    [ -f "$work/run/summary.json" ] || return 0
    best=$(python3 - "$work/run/summary.json" "$best" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
row = [s["solved"], s["iterations"], s["sim_steps"], s.get("physics_steps", s["sim_steps"]), s["wall_seconds"], s["trace_hash"]]
old = sys.argv[2].split(",") if sys.argv[2] else None
if old is None or float(old[4]) > row[4]:
    print(",".join(str(x).lower() if isinstance(x, bool) else str(x) for x in row))
else:
    print(sys.argv[2])
EOF
)
  done
  python3 - "$kind" "$scene" "$backend" "$config" "$seed" "$best" >> "$csv" <<'EOF'
import sys
kind, scene, backend, config, seed, best = sys.argv[1:7]
solved, iterations, steps, physics, wall, hash_ = best.split(",")
print(f"{kind},{scene},{backend},{config},{seed},{solved},{iterations},{steps},{physics},{wall},{1e6 * float(wall) / max(1, int(steps)):.3f},{hash_}")
EOF
}

for n in $chains; do
  echo "== chain$n analytic" >&2
  run chain "chain$n" analytic default 1
done
# chainN has no physics world (`world:`), so Bullet cannot run it; should it get one,
# its rows follow here.
if "$bin" solve chain2 --backend bullet -q > /dev/null 2>&1; then
  for n in $chains; do
    echo "== chain$n bullet" >&2
    run chain "chain$n" bullet default 1
  done
else
  echo "chainN has no physics world: no Bullet rows" > "$work/no_bullet_chain"
fi
for f in $families; do
  for b in analytic bullet; do
    echo "== $f $b" >&2
    run family "$f" "$b" default 1
  done
done
for seed in 1 2 3; do
  echo "== paper_arm2dof bullet seed $seed" >&2
  run paper scenes/paper_arm2dof.yaml bullet default "$seed"
done

# Raw Bullet: bare stepSimulation of the 2-DOF world, per fixed physics step.
raw_ns=""
if [ -x "$micro" ]; then
  raw_ns=$("$micro" --benchmark_filter='^BM_RawBulletStep$' --benchmark_repetitions=5 --benchmark_format=json 2> /dev/null |
    python3 -c 'import json,sys; b=[x for x in json.load(sys.stdin)["benchmarks"] if x.get("aggregate_name")=="median"]; print(b[0]["real_time"] if b else "")')
fi

{
date -u +"date: %Y-%m-%dT%H:%MZ"
echo "commit: $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- learning sim scenes experiment app || echo ' (modified)')"
echo "load before: $load_before"
[ -f "$work/no_bullet_chain" ] && cat "$work/no_bullet_chain"
python3 - "$csv" "$raw_ns" <<'EOF'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
raw_ns = float(sys.argv[2]) if sys.argv[2] else None

def fit(points):  # least squares slope of log y over log x
    xs = [math.log(x) for x, _ in points]; ys = [math.log(y) for _, y in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)

print("chainN, default configuration, seed 1 (fastest of the repeats)\n")
print(f"{'scene':<12}{'backend':<10}{'solved':<8}{'iter':>5}{'steps':>10}{'wall s':>10}{'us/step':>10}")
for backend in ("analytic", "bullet"):
    chain = [r for r in rows if r["kind"] == "chain" and r["backend"] == backend]
    for r in chain:
        print(f"{r['scene']:<12}{backend:<10}{r['solved']:<8}{r['iterations']:>5}{r['sim_steps']:>10}"
              f"{float(r['wall_seconds']):>10.3f}{float(r['us_per_step']):>10.2f}")
    pts = [(int(r["scene"][5:]), r) for r in chain]
    if len(pts) >= 2:
        wall = fit([(n, float(r["wall_seconds"])) for n, r in pts])
        per = fit([(n, float(r["us_per_step"])) for n, r in pts])
        first, last = pts[0], pts[-1]
        ratio = float(last[1]["us_per_step"]) / float(first[1]["us_per_step"])
        print(f"  {backend}: wall ~ N^{wall:.2f}, per step ~ N^{per:.2f}; per step at chain{last[0]} / chain{first[0]} = {ratio:.2f}")
print("\nfamily instances, default configuration, seed 1\n")
for r in rows:
    if r["kind"] == "family":
        print(f"{r['scene']:<22}{r['backend']:<10}{r['solved']:<8}{r['iterations']:>5}{r['sim_steps']:>10}"
              f"{float(r['wall_seconds']):>10.3f}{float(r['us_per_step']):>10.2f}")
print("\npaper_arm2dof on Bullet, default configuration: solve wall against raw Bullet physics\n")
for r in rows:
    if r["kind"] == "paper":
        line = (f"seed {r['seed']}: solved {r['solved']}, {r['physics_steps']} physics steps, "
                f"wall {float(r['wall_seconds']):.3f} s")
        if raw_ns:
            physics = int(r["physics_steps"]) * raw_ns * 1e-9
            line += f", raw Bullet {physics:.3f} s ({raw_ns:.0f} ns/step), ratio {float(r['wall_seconds']) / physics:.2f}"
        print(line)
EOF
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out/scaling.txt"
cat "$out/scaling.txt"
