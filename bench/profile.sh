#!/usr/bin/env bash
# bench/profile.sh [BUILD_DIR] [FRAME_DIR]: where a loosely-timed `orbvp run` spends its time, per
# area, in instructions counted by valgrind's callgrind (the same count on a busy machine as on an
# idle one, unlike seconds), beside the reference model's `orbvp extract` on the same frames.
# Prints a Markdown table; run from the repository root. Needs valgrind (Debian: valgrind).
#
# The areas are sums of callgrind's exclusive counts by function name (the patterns below), so
# each instruction is in one area: the kernels are the reference model's own functions, which the
# blocks call; what the simulation spends besides them is the platform's overhead.
set -euo pipefail
build=${1:-build}
frames=${2:-scenarios/frames/tum_fr3_office}
orbvp=$build/platform/orbvp
command -v valgrind >/dev/null || { echo "profile.sh: valgrind is not installed" >&2; exit 2; }
[[ -x $orbvp ]] || { echo "profile.sh: $orbvp: not built" >&2; exit 2; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/orbvp_profile.XXXXXX")
trap 'rm -rf -- "$tmp"' EXIT
printf 'frames:\n  folder: %s\n' "$(realpath "$frames")" >"$tmp/profile.yaml"

valgrind --tool=callgrind --callgrind-out-file="$tmp/run.out" "$orbvp" run "$tmp/profile.yaml" -o "$tmp/out" -q \
  2>"$tmp/run.log" || { cat "$tmp/run.log" >&2; exit 1; }
n=$(($(wc -l <"$tmp/out/trace.csv") - 1))  # one row per frame
model=0
for f in "$frames"/*.png; do
  valgrind --tool=callgrind --callgrind-out-file="$tmp/model.out" '--toggle-collect=orbvp::OrbExtractor::extract*' \
    "$orbvp" extract "$f" -o "$tmp/model.csv" -q 2>"$tmp/model.log" || { cat "$tmp/model.log" >&2; exit 1; }
  model=$((model + $(callgrind_annotate "$tmp/model.out" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')))
done

# Inclusive counts of the anchors (decoding thread, outputs, simulation), then exclusive counts
# by area; the simulation is what sc_start ran less the outputs written as frames came.
callgrind_annotate --inclusive=yes --threshold=100 "$tmp/run.out" >"$tmp/inclusive.txt"
callgrind_annotate --threshold=100 "$tmp/run.out" >"$tmp/exclusive.txt"
awk -v n="$n" -v model="$model" '
function count(s) { gsub(",", "", s); return s + 0 }
FNR == NR {
  c = count($1)
  if ($0 ~ /PROGRAM TOTALS/) total = c
  else if ($0 ~ /:sc_core::sc_start\(\) /) sim = c
  else if ($0 ~ /:orbvp::FrameDecoder::run\(\)/) decode = c
  else if ($0 ~ /:orbvp::RunOutputs::(on_frame|on_command)\(/) during += c  # called by the simulation
  else if ($0 ~ /:orbvp::RunOutputs::finish/) after = c
  next
}
/^ *[0-9,]+ \(/ {
  c = count($1)
  if ($0 ~ /orbvp::(FastDetector|GaussianFilter|BilinearResizer)::|orbvp::describe\(|rotate_avx2|rotate_pattern|disc_moments|orbvp::orientation\(|truncate_moments|no_arc/) kernels += c
  else if ($0 ~ /orbvp::sw::SlamFrontend::/) slam += c
  else if ($0 ~ /libsystemc/) systemc += c
  else if ($0 ~ /LineBuffer|OnChipRam|Ram1|DmiCache|AcceleratorBlock::access/) memory += c
  else if ($0 ~ /b_transport|BusMaster|AxiInterconnect|BusChannels|TransferLog|DdrMemory|DdrTiming|AddressDecoder|RegisterBank|send_command|_socket|callback_binder|tlm_generic_payload|L2Cache|ProtocolChecker/) bus += c
  else if ($0 ~ /Module::|ControlUnit|LevelExtraction|LevelSchedule|AcceleratorBlock::/) blocks += c
}
END {
  simulation = sim - during
  other = simulation - kernels - slam - systemc - memory - bus - blocks
  startup = total - sim - decode - after
  printf "%d frames; instructions per frame (M), callgrind\n\n| area | M instructions / frame | share of the simulation |\n|---|---:|---:|\n", n
  row("kernels (the reference model'"'"'s functions, called by the blocks)", kernels)
  row("on-chip memories, line buffers, DMI", memory)
  row("bus transactions (TLM sockets, interconnect, DDR, registers)", bus)
  row("blocks'"'"' and Control Unit'"'"'s command handling", blocks)
  row("SystemC kernel (scheduling, time)", systemc)
  row("ARM task: SLAM front end (tracking)", slam)
  row("other (copies, allocation, the C++ library)", other)
  printf "| **simulation** | **%.1f** | |\n", simulation / n / 1e6
  printf "| output writing (traces, feature CSVs, power, report) | %.1f | |\n", (during + after) / n / 1e6
  printf "| frame decoding (its own thread) | %.1f | |\n", decode / n / 1e6
  printf "| start-up, elaboration, end | %.1f | |\n", startup / n / 1e6
  printf "| **whole process** | **%.1f** | |\n", total / n / 1e6
  printf "| reference model (`orbvp extract`: OrbExtractor::extract) | %.1f | |\n\n", model / n / 1e6
  printf "simulation / reference model: %.2fx in instructions\n", simulation / model
}
function row(name, c) { printf "| %s | %.1f | %.0f %% |\n", name, c / n / 1e6, 100 * c / simulation }
' "$tmp/inclusive.txt" "$tmp/exclusive.txt"
