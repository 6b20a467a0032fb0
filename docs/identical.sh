#!/usr/bin/env bash
# The behaviour check of a restructuring: `decomp batch` JSON over the shared data and the
# fixtures lifted into 3D, for the sets, strategies and options that docs/algorithm.md names.
# Run it with the binary before and after a change and compare the folders:
#   docs/identical.sh OLD/decomp /tmp/before && docs/identical.sh target/release/decomp /tmp/after
#   diff -r /tmp/before /tmp/after
# Needs ../shared/data. Takes about 10 minutes on two cores.
set -euo pipefail
bin=$(realpath "$1"); out=$2
cd "$(dirname "$0")/.."
data=../shared/data
rm -rf "$out"; mkdir -p "$out"
run() { # NAME INPUT... -- OPTIONS...
  local name=$1; shift; local inputs=()
  while [ "$1" != "--" ]; do inputs+=("$1"); shift; done; shift
  "$bin" batch "${inputs[@]}" --out "$out/$name" --jobs 2 "$@" >/dev/null 2>&1 || echo "failed: $name"
}
for set in minjerk-7 minjerk-51; do
  for s in paper refined optimal; do
    run "uci-$set-$s" $data/uci_chartraj -- --set $set --strategy $s
    run "pbdlib-$set-$s" $data/pbdlib_2dletters -- --set $set --strategy $s
  done
done
for s in paper refined; do run "unipen-minjerk-51-$s" $data/unipen_nici -- --set minjerk-51 --strategy $s; done
# The fixtures lifted into 3D: z = 0.3 x extent x sin(k / 15).
lift=$(mktemp -d)
for f in tests/fixtures/uci/[a-z]_[0-9]*.csv tests/fixtures/pbdlib/*_demo*.csv; do
  awk -F, 'NR==1 {next} {x[NR]=$1; y[NR]=$2; n=NR}
    END {minx=x[2]; maxx=x[2]; miny=y[2]; maxy=y[2]
      for (i=2;i<=n;i++) {if (x[i]<minx) minx=x[i]; if (x[i]>maxx) maxx=x[i]; if (y[i]<miny) miny=y[i]; if (y[i]>maxy) maxy=y[i]}
      e=maxx-minx; if (maxy-miny>e) e=maxy-miny
      print "x,y,z"; for (i=2;i<=n;i++) printf "%s,%s,%.9g\n", x[i], y[i], 0.3*e*sin((i-2)/15)}' \
    "$f" > "$lift/$(basename "$(dirname "$f")")-$(basename "$f")"
done
for set in minjerk-51 sets/dmp-minjerk-7.ron; do
  for s in paper refined optimal; do run "3d-$(basename $set .ron)-$s" "$lift" -- --set $set --strategy $s; done
done
rm -rf "$lift"
run uci-time $data/uci_chartraj -- --set minjerk-51 --align time
run uci-arcs $data/uci_chartraj -- --set sets/arcs.ron
for r in crossing band; do
  for s in refined optimal; do run "uci-$r-$s" $data/uci_chartraj -- --set minjerk-51 --strategy $s --stop-rule $r; done
done
echo "written to $out"
