#!/usr/bin/env bash
# Zone build time of the capsule robot against its mesh twin (docs/benchmarks.md, "Mesh
# collision"): the same roadmap, the same grasps, one thread, the twin checked as convex hulls
# (the default) and as triangle BVHs (mesh_collision: mesh).
#
#   bench/mesh_collision.sh [--build DIR] [--store FILE] [--only capsule,hull,mesh]
#
# --store: a ring_card roadmap store (copied, never written); default: grown once from the
# puzzle's queries.yaml into a temporary directory (`regrip roadmap build`).
# Prints one markdown table row per robot: wall time, CPU time (user + system: on a shared
# machine the fairer figure), and the triangles of its collision meshes.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
store=""
only="capsule,hull,mesh"
while (($#)); do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --store) store="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    *) echo "usage: $0 [--build DIR] [--store FILE] [--only capsule,hull,mesh]" >&2; exit 2 ;;
  esac
done
regrip="$build/regrip"
[ -x "$regrip" ] || { echo "no $regrip: build it first (cmake --build build --target regrip)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
if [ -z "$store" ]; then
  store="$work/roadmap.db"
  echo "growing the roadmap from queries.yaml into $store" >&2
  "$regrip" roadmap build --store "$store" >/dev/null
fi
twin="$root/test/data/robot/pr2_twin"
declare -A robot_file=(
  [capsule]="$root/data/puzzles/ring_card/robot.yaml"
  [hull]="$twin/ring_card.yaml"
  [mesh]="$twin/ring_card_mesh.yaml"
)
declare -A what=([capsule]="capsules (boxes, spheres, cylinders)" [hull]="mesh twin as convex hulls" [mesh]="mesh twin as triangle BVHs")
triangles() {  # binary STL: the count is the 4 bytes after the 80-byte header
  local n=0 f
  for f in "$twin"/meshes/*.stl; do n=$((n + $(od -An -t u4 -j 80 -N 4 "$f"))); done
  echo "$n"
}
echo "| robot | collision | triangles | zones build wall [s] | CPU [s] |"
echo "|---|---|---|---|---|"
for kind in ${only//,/ }; do
  cp "$store" "$work/$kind.db"
  tri="-"
  [ "$kind" != capsule ] && tri="$(triangles)"
  /usr/bin/time -f "%e %U %S" -o "$work/$kind.time" \
    "$regrip" zones build --store "$work/$kind.db" --robot "${robot_file[$kind]}" --threads 1 --all >"$work/$kind.log" 2>&1
  read -r wall user sys <"$work/$kind.time"
  cpu="$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.1f", u + s }')"
  echo "| $kind | ${what[$kind]} | $tri | $wall | $cpu |"
  grep -E "^zones .*records" "$work/$kind.log" | tr '\r' '\n' | tail -1 | sed 's/^/<!-- /; s/$/ -->/'
done
