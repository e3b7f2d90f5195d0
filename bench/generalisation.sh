#!/bin/bash
# Change detection on shafts unlike the presets: variants of the demo (and of rect60) made with
# `shaftwatch simulate --config`, each run through a whole `inspect` with the defaults and
# scored against its truth.json by the issue's rules (docs/change-detection.md, "Known limits").
#
#   bench/generalisation.sh SHAFTWATCH SCORER OUT [VARIANT...]
#
# SHAFTWATCH is the shaftwatch binary, SCORER the cloudcompare_bridge of a bench build (its
# `score` verb: build/release/bench/cloudcompare/cloudcompare_bridge). Without VARIANTs, all of
# them run (about 3 minutes on 2 cores). OUT/summary.txt gets one line per variant; each
# variant's data, inspect output and score stay in OUT/NAME/.
set -euo pipefail

if [[ $# -lt 3 ]]; then
  sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
shaftwatch=$1 scorer=$2 out=$3
shift 3

# name|preset|seed|--config JSON
variants=(
  'seed5|demo|5|{}'
  'noise10|demo|1|{"range_noise_m":0.01}'
  'bare|demo|1|{"buntons":false,"guide_rails":false,"pipe_column":false,"changes":[{"type":"bulge","depth_m":8,"bearing_deg":30,"width_m":1,"height_m":1,"displacement_m":0.15},{"type":"spall","depth_m":15.5,"bearing_deg":200,"width_m":0.6,"height_m":0.5,"displacement_m":0.08},{"type":"spall","depth_m":20,"bearing_deg":300,"width_m":0.4,"height_m":0.4,"displacement_m":0.04}]}'
  'sparse|demo|1|{"frame_spacing_m":1.0}'
  'dense|demo|1|{"frame_spacing_m":0.25}'
  'along10|demo|1|{"current_along_drift_per_m":0.01}'
  'start-off|demo|1|{"current_initial_offset_m":[0.1,-0.08,0.1],"current_initial_yaw_deg":2}'
  'attitude|demo|1|{"current_roll_pitch_noise_deg":0.2}'
  'attitude-both|demo|1|{"reference_roll_pitch_noise_deg":0.2,"current_roll_pitch_noise_deg":0.2}'
  'attitude-both0.5|demo|1|{"reference_roll_pitch_noise_deg":0.5,"current_roll_pitch_noise_deg":0.5}'
  'drift|demo|1|{"current_lateral_drift_per_m":0.012,"current_yaw_drift_deg_per_m":0.02}'
  'rough|demo|1|{"roughness_amplitude_m":0.045,"undulation_amplitude_m":0.1,"pipe_position_m":[-1.6,-0.6]}'
  'incline4|demo|1|{"inclination_deg":4}'
  'meander|demo|1|{"meander_amplitude_m":0.3,"meander_wavelength_m":20}'
  'meander-strong|demo|1|{"meander_amplitude_m":0.5,"meander_wavelength_m":10}'
  'radius3.5|demo|1|{"radius_m":3.5}'
  'radius4|demo|1|{"radius_m":4.0}'
  'radius5|demo|1|{"radius_m":5.0}'
  'profiler|demo|1|{"sensor":"profiler"}'
  'rect-seed3|rect60|3|{}'
)

mkdir -p "$out"
for entry in "${variants[@]}"; do
  IFS='|' read -r name preset seed config <<<"$entry"
  if [[ $# -gt 0 ]] && [[ ! " $* " == *" $name "* ]]; then continue; fi
  dir=$out/$name
  rm -rf "$dir"
  mkdir -p "$dir"
  echo "$config" >"$dir/config.json"
  if ! "$shaftwatch" simulate --preset "$preset" --seed "$seed" --config "$dir/config.json" \
    --out "$dir/data" --quiet >"$dir/simulate.log" 2>&1; then
    echo "$name: simulate failed: $(tail -1 "$dir/simulate.log")" | tee -a "$out/summary.txt"
    continue
  fi
  # A failed inspect is reported by the scorer (no changes.json) and the next variant runs.
  /usr/bin/time -f "%e s, %M KB" -o "$dir/time.txt" \
    "$shaftwatch" inspect --quiet "$dir/data/reference" "$dir/data/current" --out "$dir/inspect" \
    >"$dir/inspect.log" 2>&1 || true
  "$scorer" score "$dir/inspect/changes.json" "$dir/data/truth.json" >"$dir/score.txt" 2>&1 || true
  line="$name: $(head -1 "$dir/score.txt"); $(cat "$dir/time.txt")"
  echo "$line"
  echo "$line" >>"$out/summary.txt"
done
