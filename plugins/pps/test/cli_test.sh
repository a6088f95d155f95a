#!/usr/bin/env bash
# End-to-end test of the pps CLI commands: pps-montecarlo -> learn -> pps-plot, and the
# exit code 2 with a located message for bad input. Usage: cli_test.sh PERISKIN_BINARY
set -u
P="$1"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect_rc() {  # expect_rc CODE PATTERN cmd...
  local code=$1 pat=$2; shift 2
  "$@" >"$T/out" 2>"$T/err"; local rc=$?
  [ "$rc" = "$code" ] || { cat "$T/out" "$T/err"; fail "exit $rc (expected $code): $*"; }
  [ -z "$pat" ] || grep -q -- "$pat" "$T/err" "$T/out" || { cat "$T/err"; fail "no '$pat' in output of: $*"; }
}

expect_rc 0 "" "$P" pps-montecarlo --scenario clean --objects 200 --out "$T/ev.csv" --params-out "$T/p.json"
expect_rc 0 '"offset_m"' "$P" learn --events "$T/ev.csv" --params "$T/p.json" --out "$T/m.json" --ini "$T/m.ini"
[ -s "$T/m.json" ] || fail "no model written"
[ "$(wc -l < "$T/m_histograms.csv")" = 33 ] || fail "histogram CSV should have 1 + 32 lines"
head -1 "$T/m_histograms.csv" | grep -qx 'taxel,d_bin,ttc_bin,d_lo,d_hi,ttc_lo,ttc_hi,positive,negative' || fail "histogram header"
grep -q '^\[taxel\]' "$T/m.ini" || fail "ini export"

# Bad events CSVs: exit 2, file and line named.
printf 'event,t,x,y,z,vx,vy,touched\n1,0,0,0,0.1,0,0,1\n' > "$T/bad1.csv"
expect_rc 2 "bad1.csv:1: missing column(s) vz" "$P" learn --events "$T/bad1.csv" --out "$T/x.json"
printf 'event,t,x,y,z,vx,vy,vz,touched\n1,0,0,0,0.1,0,0,-1,1\n1,0.05,0,0,NaN,0,0,-1,1\n' > "$T/bad2.csv"
expect_rc 2 "bad2.csv:3: column 'z': expected a finite number" "$P" learn --events "$T/bad2.csv" --out "$T/x.json"
printf 'event,t,x,y,z,vx,vy,vz,touched\n1,0,0,0,zero,0,0,-1,1\n' > "$T/bad3.csv"
expect_rc 2 "bad3.csv:2: column 'z': expected a number" "$P" learn --events "$T/bad3.csv" --out "$T/x.json"
[ ! -e "$T/x.json" ] || fail "a model was written from bad input"
echo '{"representation": {"d_bins": -1}}' > "$T/badp.json"
expect_rc 2 "d_bins" "$P" learn --events "$T/ev.csv" --params "$T/badp.json" --out "$T/x.json"
expect_rc 2 "preset" "$P" learn --events "$T/ev.csv" --preset nonsense --out "$T/x.json"

# Offset analysis (Fig 8) on the learned model; a 1D model is refused.
expect_rc 0 '"regression_offset_m"' "$P" pps-offsets "$T/m.json" --out "$T/off.json"
[ -s "$T/off.json" ] || fail "offsets JSON not written"
expect_rc 0 "" "$P" learn --events "$T/ev.csv" --preset distance-only --out "$T/m1d.json"
expect_rc 2 "needs a 2D" "$P" pps-offsets "$T/m1d.json"

# Bad model files.
head -c 200 "$T/m.json" > "$T/trunc.json"
expect_rc 2 "trunc.json:" "$P" pps-plot "$T/trunc.json" --taxel 0 --out "$T/plots"
expect_rc 2 "no taxel 7" "$P" pps-plot "$T/m.json" --taxel 7 --out "$T/plots"

# Plots, where matplotlib is installed.
PY=${PERISKIN_PYTHON:-/usr/bin/python3}
if "$PY" -c 'import matplotlib' 2>/dev/null; then
  expect_rc 0 "" "$P" pps-plot "$T/m.json" --taxel 0 --out "$T/plots"
  [ -s "$T/plots/taxel_0_surface.png" ] && [ -s "$T/plots/taxel_0_heatmap.png" ] || fail "no PNGs"
else
  echo "note: matplotlib not found for $PY; plot step skipped"
fi
echo "pps cli: all checks passed"
