#!/usr/bin/env bash
# The readings of the paper that its text leaves open (the unit of H, which way eq 12's
# moment turns, the point it is taken about), each run through the truck gust case.
# Prints one markdown table row per reading and variant (docs/theory.md quotes it).
#   scripts/readings_study.sh [build/bin/truck_gust] [extra --set options...]
set -euo pipefail
exe=${1:-build/bin/truck_gust}
shift || true
out=$(mktemp -d)
echo "| H unit | moment sign | moment about | variant | max abs Y [m] | max psi [deg] | min psi [deg] | peak Mw [N m] | trough Mw [N m] | spun out [s] |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for unit in N/m N/cm N/mm; do
  for sign in -1 1; do
    for ref in cg mid_wheelbase; do
      "$exe" --set driver.H_unit=$unit --set aero.moment_sign=$sign --set aero.moment_reference=$ref "$@" \
             --out "$out" > /dev/null 2>&1 || true
      tail -n +7 "$out/summary.md" | sed '/^$/d' | while IFS='|' read -r _ variant y pmax pmin fw mwp mwt drv spin _; do
        echo "| $unit | $sign | $ref |$variant|$y|$pmax|$pmin|$mwp|$mwt|$spin|"
      done
    done
  done
done
rm -rf "$out"
