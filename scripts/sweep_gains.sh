#!/usr/bin/env bash
# Sweeps any scenario values (gains or not) over a Cartesian grid, in parallel, resumably.
#
#   scripts/sweep_gains.sh SCENARIO -o DIR [-j N] [--no-run | --chunks C] KEY=V1,V2,... [KEY=START:STOP:STEP ...]
#
# KEY is any `tiltsim run --set` key (gains.kp_phi, vehicle.mass, sim.integrator, seed, ...).
# Values are a comma-separated list (commas inside [...] or {...} do not split:
# initial.position=[0,0,1],[0,0,2]), an inclusive numeric range START:STOP:STEP (STEP > 0), or an
# inclusive integer range START:STOP (a Monte Carlo over seeds: seed=1:200).
#
# Writes, under DIR:
#   jobs.txt      one `tiltsim run ...` command line per run (all runs), for other executors
#   pending.txt   the lines of jobs.txt whose run is not complete (when this script ends)
#   batch.txt     the runs to do when the script started, as a `tiltsim batch` jobs file
#   runs/NAME.csv, NAME.summary.csv, NAME.yaml (effective configuration), NAME.log (stderr),
#   NAME.exit     (the run's exit code; with its summary, what tells a complete run, below)
#   summary.csv   one row per run, in grid order: the swept keys (full dotted names), exit_code,
#                 then the fields of `tiltsim run --summary` (empty for a run that wrote none)
#
# Runs the runs to do with `tiltsim batch DIR/batch.txt -j N --status DIR/batch.status --logs
# --keep-going` (N workers, default: all cores): one process start per worker, not per run.
# batch.status gets a line per run as it ends, so a sweep that was interrupted (killed, the
# machine rebooted) knows on its next start which runs finished. A failing run is recorded with
# its exit code and never stops the sweep. A rerun skips complete runs: exit 0 or 1 with a summary
# whose diverged agrees and whose input_hash is the one `tiltsim batch --dry-run` gives the run
# now (else stale: redone), CSV and configuration not empty; or exit 2 for a line still refused.
# Anything else (exit 3, a signal, an empty or missing summary, CSV or log: a full disk) is redone.
# --no-run: write jobs.txt and pending.txt and collect summary.csv from the complete runs; run
# nothing (use after running jobs.txt or the chunks elsewhere).
# --chunks C: as --no-run, and also split the runs to do into C `tiltsim batch` jobs files (fewer
# when fewer runs are to do), consecutive runs in grid order, sizes differing by at most one:
#   chunks/K.txt  chunk K (K = 1..C), a `tiltsim batch` jobs file
#   chunks.txt    line K: the shell command that runs chunk K in one process (on -j N workers,
#                 default 1) with `--status chunks/K.status --logs --keep-going`; exit: the batch's
#                 (the largest of its runs')
#   e.g. in a Slurm array task: sed -n "${SLURM_ARRAY_TASK_ID}p" DIR/chunks.txt | bash
#   or over ssh:                parallel --sshloginfile nodes.txt < DIR/chunks.txt
# The chunks' status files are collected (into NAME.exit) by the next invocation, --no-run or
# --chunks; rerun --chunks after an interrupted run of the chunks to chunk only what is left.
# Binary: $TILTSIM, else tiltsim on PATH, else build/tiltsim.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/tiltsim_bin.sh"

usage() { sed -n '2,40p' "$0" | sed 's/^# \{0,1\}//'; }
die() { echo "sweep_gains: error: $*" >&2; exit 2; }

scenario="" outdir="" jobs="" no_run=0 chunks=""
keys=() specs=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    -o) [[ $# -ge 2 ]] || die "-o needs a directory"; outdir="$2"; shift 2 ;;
    -j) [[ $# -ge 2 ]] || die "-j needs a number"; jobs="$2"; shift 2 ;;
    --no-run) no_run=1; shift ;;
    --chunks) [[ $# -ge 2 ]] || die "--chunks needs a number"; chunks="$2"; no_run=1; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    -*) die "unknown option $1 (see --help)" ;;
    *=*) keys+=("${1%%=*}"); specs+=("${1#*=}"); shift ;;
    *) [[ -z "$scenario" ]] || die "unexpected argument '$1' (KEY=VALUES expected)"; scenario="$1"; shift ;;
  esac
done
[[ -n "$scenario" ]] || { usage >&2; die "no SCENARIO"; }
[[ -n "$outdir" ]] || die "no output directory (-o DIR)"
[[ ${#keys[@]} -gt 0 ]] || die "nothing to sweep (give KEY=V1,V2,... or KEY=START:STOP:STEP)"
[[ -f "$scenario" ]] || die "scenario '$scenario' not found"
[[ -z "$chunks" || "$chunks" =~ ^[1-9][0-9]*$ ]] || die "--chunks wants a whole number >= 1 (got '$chunks')"
if [[ -z "$jobs" && -n "$chunks" ]]; then jobs=1; fi
[[ -z "$jobs" ]] && jobs="$(nproc 2>/dev/null || echo 1)"
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || die "-j wants a whole number >= 1 (got '$jobs')"
for k in "${keys[@]}"; do
  [[ "$k" =~ ^[A-Za-z0-9_]+(\[[0-9]+\])*(\.[A-Za-z0-9_]+(\[[0-9]+\])*)*$ ]] || die "bad key '$k'"
done
tiltsim="$(find_tiltsim)" || exit 2
scenario="$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")"
mkdir -p "$outdir/runs"
outdir="$(cd "$outdir" && pwd)"

number_re='^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$'

# Values of one spec, one per line.
expand() {
  local spec="$1" key="$2"
  IFS=: read -r a b s extra <<<"$spec"
  if [[ "$spec" =~ ^[-+]?[0-9]+:[-+]?[0-9]+$ ]]; then
    [[ $((b)) -ge $((a)) ]] || die "$key=$spec: an integer range needs STOP >= START"
    seq "$((a))" "$((b))"
    return
  fi
  if [[ "$spec" == *:*:* && -z "${extra:-}" && "$a" =~ $number_re && "$b" =~ $number_re && "$s" =~ $number_re ]]; then
    awk -v a="$a" -v b="$b" -v s="$s" 'BEGIN {
      if (!(s > 0) || b < a) exit 1
      n = int((b - a) / s + 1e-9)
      for (i = 0; i <= n; i++) printf "%.12g\n", a + i * s
    }' || die "$key=$spec: a range needs STEP > 0 and STOP >= START"
    return
  fi
  # Split at commas outside brackets and braces.
  local depth=0 current="" c i
  for ((i = 0; i < ${#spec}; i++)); do
    c="${spec:i:1}"
    case "$c" in
      '['|'{') depth=$((depth + 1)) ;;
      ']'|'}') depth=$((depth - 1)) ;;
    esac
    if [[ "$c" == , && $depth -eq 0 ]]; then
      printf '%s\n' "$current"; current=""
    else
      current+="$c"
    fi
  done
  printf '%s\n' "$current"
}

# q VALUE: sets Q to VALUE single-quoted for the shell. cell VALUE: sets C to VALUE as a CSV cell.
# (Variables rather than $(...), which would fork once per call.)
q() { Q="'${1//\'/\'\\\'\'}'"; }
# b VALUE: sets B to VALUE quoted for a `tiltsim batch` line (CLI11 takes ', " or ` as quotes).
b() {
  local c
  for c in "'" '"' '`'; do
    [[ "$1" == *"$c"* ]] || { B="$c$1$c"; return; }
  done
  die "value '$1' holds all three quote characters"
}
cell() { if [[ "$1" == *[,\"]* ]]; then C="\"${1//\"/\"\"}\""; else C="$1"; fi; }

# all_values holds every key's values back to back; key i's start at offsets[i].
all_values=() offsets=() counts=()
total=1
for i in "${!keys[@]}"; do
  list="$(expand "${specs[$i]}" "${keys[$i]}")"
  mapfile -t these <<<"$list"
  offsets[$i]=${#all_values[@]}
  counts[$i]=${#these[@]}
  all_values+=("${these[@]}")
  total=$((total * counts[i]))
done

# Cartesian product, first key slowest (an odometer over the value indices).
declare -a run_names run_values run_lines
declare -A seen
idx=()
for i in "${!keys[@]}"; do idx[$i]=0; done
for ((r = 0; r < total; r++)); do
  name="" values=""
  for i in "${!keys[@]}"; do
    v="${all_values[$((offsets[i] + idx[i]))]}"
    values+="$v"$'\x1f'
    part="${keys[$i]}=$v"
    name+="${name:+__}${part//[^A-Za-z0-9._=+-]/_}"
  done
  if [[ ${#name} -gt 200 ]]; then name="run-$(printf '%s' "$values" | cksum | cut -d' ' -f1)"; fi
  [[ -z "${seen[$name]:-}" ]] || die "two runs map to the same name '$name' (repeated value?)"
  seen[$name]=1
  run_names[$r]="$name"
  run_values[$r]="$values"
  for ((i = ${#keys[@]} - 1; i >= 0; i--)); do
    idx[$i]=$((idx[i] + 1))
    [[ ${idx[i]} -lt ${counts[i]} ]] && break
    idx[$i]=0
  done
done

# The exit codes of the runs that `tiltsim batch` finished (DIR/batch.status and the chunks'
# DIR/chunks/K.status, "LINE EXIT OUTPUT" per run), as NAME.exit files; also those of a batch that
# was interrupted before it was collected.
collect_status() {
  local status line code out
  for status in "$outdir/batch.status" "$outdir"/chunks/*.status; do
    [[ -f "$status" ]] || continue
    while read -r line code out; do
      [[ "$code" =~ ^[0-9]+$ && "$out" == "$outdir/runs/"*.csv ]] || continue
      printf '%s\n' "$code" >"${out%.csv}.exit.tmp" && mv "${out%.csv}.exit.tmp" "${out%.csv}.exit"
    done <"$status"
    rm -f "$status"
  done
}
collect_status

# Each run's `tiltsim batch` line (all runs; batch.txt gets those to do), and what `tiltsim batch
# --dry-run` says of it now: its input hash (the `input_hash` its summary will hold), or the bad-input
# message that rejects it (a value the loader refuses: the run's outcome is exit 2, recorded by
# `tiltsim batch --keep-going`, which runs the good lines and records each bad one as exit 2).
declare -a batch_lines
: >"$outdir/plan.txt.tmp"
for ((r = 0; r < total; r++)); do
  base="$outdir/runs/${run_names[$r]}"
  b "$scenario"; batch_line="$B"
  IFS=$'\x1f' read -r -a vals <<<"${run_values[$r]}"
  for i in "${!keys[@]}"; do b "${keys[$i]}=${vals[$i]}"; batch_line+=" --set $B"; done
  b "$base.csv"; batch_line+=" -q -o $B"
  b "$base.summary.csv"; batch_line+=" --summary $B"
  b "$base.yaml"; batch_line+=" --dump-config $B"
  batch_lines[$r]="$batch_line"
  printf '%s\n' "$batch_line" >>"$outdir/plan.txt.tmp"
done
mv "$outdir/plan.txt.tmp" "$outdir/plan.txt"
declare -A planned_hash rejected
plan_code=0
"$tiltsim" batch "$outdir/plan.txt" --dry-run >"$outdir/plan.out" 2>"$outdir/plan.err" || plan_code=$?
[[ $plan_code -eq 0 || $plan_code -eq 2 ]] || die "tiltsim batch --dry-run failed (exit $plan_code): $(head -c 500 "$outdir/plan.err")"
while read -r line hash _; do planned_hash[$line]="$hash"; done <"$outdir/plan.out"
prefix="tiltsim: error: $outdir/plan.txt:"
while IFS= read -r msg; do
  [[ "$msg" == "$prefix"* ]] || continue
  rest="${msg#"$prefix"}"
  line="${rest%%:*}"
  [[ "$line" =~ ^[0-9]+$ ]] && rejected[$line]="tiltsim: error: ${rest#*:1: }"
done <"$outdir/plan.err"
for ((r = 0; r < total; r++)); do
  [[ -n "${planned_hash[$((r + 1))]:-}" || -n "${rejected[$((r + 1))]:-}" ]] ||
    die "tiltsim batch --dry-run said nothing of run $((r + 1)): $(head -c 500 "$outdir/plan.err")"
done
rm -f "$outdir/plan.txt" "$outdir/plan.out" "$outdir/plan.err"

# The input_hash and diverged fields of every summary there is (one awk for all: a process start
# costs milliseconds), as "FILE<TAB>HASH<TAB>DIVERGED"; a summary without its row gives nothing.
declare -A summary_hash summary_diverged
read_summaries() {
  summary_hash=() summary_diverged=()
  local file hash diverged
  while IFS=$'\t' read -r file hash diverged; do
    summary_hash[$file]="$hash" summary_diverged[$file]="$diverged"
  done < <(find "$outdir/runs" -maxdepth 1 -name '*.summary.csv' -size +0 -print0 | xargs -0 -r awk '
    function cells(line, out,    n, i, c, cell, quoted) {  # one CSV row: quotes, "" inside them
      n = 0; cell = ""; quoted = 0
      for (i = 1; i <= length(line); i++) {
        c = substr(line, i, 1)
        if (quoted) {
          if (c != "\"") cell = cell c
          else if (substr(line, i + 1, 1) == "\"") { cell = cell c; i++ }
          else quoted = 0
        } else if (c == "\"") quoted = 1
        else if (c == ",") { out[++n] = cell; cell = "" }
        else cell = cell c
      }
      out[++n] = cell
      return n
    }
    FNR == 1 { h = 0; d = 0; n = split($0, names, ","); for (i = 1; i <= n; i++) { if (names[i] == "input_hash") h = i; if (names[i] == "diverged") d = i } }
    FNR == 2 && h && d { cells($0, row); printf "%s\t%s\t%s\n", FILENAME, row[h], row[d] }')
}

# The state of run R now, in STATE: "rejected" (complete: exit 2 recorded, and the dry run still
# rejects its line);
# "done" (complete: exit 0 with a summary that did not diverge, or exit 1 with one that did, its
# input_hash the one the run would have now, its CSV and configuration there, a failure's log
# not empty); else a run to do: "stale" (done, but with other inputs: the scenario, its vehicle or
# gains, or the swept values changed), "failed" (ended for a reason outside the simulation: an
# exit code other than 0 and 1 — 3 internal error, 128+N killed by a signal, 2 from an output that
# could not be written — or a summary, CSV, configuration or log missing or empty, as after a full
# disk) or "new" (never finished).
run_state() {
  local r="$1" base="$outdir/runs/${run_names[$1]}" code="" hash diverged
  [[ -f "$base.exit" ]] && read -r code <"$base.exit"
  if [[ -z "$code" ]]; then STATE=new; return; fi
  if [[ -n "${rejected[$((r + 1))]:-}" ]]; then
    if [[ "$code" == 2 ]]; then STATE=rejected; else STATE=stale; fi
    return
  fi
  STATE=failed
  [[ "$code" == 0 || "$code" == 1 ]] || return 0
  [[ -s "$base.csv" && -s "$base.yaml" && -f "$base.log" ]] || return 0
  [[ "$code" == 0 || -s "$base.log" ]] || return 0
  hash="${summary_hash[$base.summary.csv]:-}" diverged="${summary_diverged[$base.summary.csv]:-}"
  [[ -n "$hash" ]] || return 0
  [[ ( "$code" == 0 && "$diverged" == false ) || ( "$code" == 1 && "$diverged" == true ) ]] || return 0
  if [[ "$hash" != "${planned_hash[$((r + 1))]}" ]]; then STATE=stale; return; fi
  STATE=done
}
complete_state() { [[ "$STATE" == done || "$STATE" == rejected ]]; }

# The job list, and the runs still to do.
read_summaries
: >"$outdir/jobs.txt.tmp"
: >"$outdir/pending.txt.tmp"
: >"$outdir/batch.txt.tmp"
pending=0 stale=() n_stale=0 n_failed=0
for ((r = 0; r < total; r++)); do
  base="$outdir/runs/${run_names[$r]}"
  q "$tiltsim"; line="$Q run"
  q "$scenario"; line+=" $Q"
  IFS=$'\x1f' read -r -a vals <<<"${run_values[$r]}"
  for i in "${!keys[@]}"; do q "${keys[$i]}=${vals[$i]}"; line+=" --set $Q"; done
  q "$base"; qb="${Q%\'}"  # quoted, open at the end: $qb.csv' etc.
  line+=" -q -o $qb.csv' --summary $qb.summary.csv' --dump-config $qb.yaml' 2>$qb.log'"
  line+="; echo \$? >$qb.exit.tmp' && mv $qb.exit.tmp' $qb.exit'"
  printf '%s\n' "$line" >>"$outdir/jobs.txt.tmp"
  run_lines[$r]="$line"
  run_state "$r"
  if ! complete_state; then
    [[ $STATE != stale ]] || n_stale=$((n_stale + 1))
    [[ $STATE != failed ]] || n_failed=$((n_failed + 1))
    printf '%s\n' "$line" >>"$outdir/pending.txt.tmp"
    printf '%s\n' "${batch_lines[$r]}" >>"$outdir/batch.txt.tmp"
    pending=$((pending + 1))
    [[ $no_run -eq 1 ]] || stale+=("$base.csv" "$base.summary.csv" "$base.yaml" "$base.exit")
  fi
done
# What an incomplete run left is removed (by one rm for all: a process start costs milliseconds).
[[ ${#stale[@]} -eq 0 ]] || printf '%s\0' "${stale[@]}" | xargs -0 rm -f --
mv "$outdir/jobs.txt.tmp" "$outdir/jobs.txt"
mv "$outdir/pending.txt.tmp" "$outdir/pending.txt"
mv "$outdir/batch.txt.tmp" "$outdir/batch.txt"

# --chunks C: batch.txt cut into min(C, pending) consecutive pieces, and the command per piece.
if [[ -n "$chunks" ]]; then
  rm -rf "$outdir/chunks" "$outdir/chunks.txt"
  mkdir "$outdir/chunks"
  n_chunks=$((pending < chunks ? pending : chunks))
  [[ $n_chunks -eq 0 ]] || awk -v n="$n_chunks" -v total="$pending" -v dir="$outdir/chunks" '
    BEGIN { size = int(total / n); extra = total % n; k = 1; left = size + (k <= extra) }
    { if (left == 0) { close(file); k++; left = size + (k <= extra) }
      file = dir "/" k ".txt"; print > file; left-- }' "$outdir/batch.txt"
  : >"$outdir/chunks.txt.tmp"
  for ((k = 1; k <= n_chunks; k++)); do
    q "$tiltsim"; line="$Q batch"
    q "$outdir/chunks/$k.txt"; line+=" $Q -j $jobs -q"
    q "$outdir/chunks/$k.status"; line+=" --status $Q --logs --keep-going"
    printf '%s\n' "$line" >>"$outdir/chunks.txt.tmp"
  done
  mv "$outdir/chunks.txt.tmp" "$outdir/chunks.txt"
fi

echo "sweep_gains: $total runs ($pending to do, $((total - pending)) complete) under $outdir; binary $tiltsim"
[[ $((n_stale + n_failed)) -eq 0 ]] || echo "sweep_gains: of the $pending to do, $n_stale stale" \
  "(input_hash differs: the scenario, its vehicle or gains changed since they ran) and $n_failed" \
  "failed outside the simulation (exit code not 0 or 1, or an empty or missing summary, CSV or log)"
[[ -z "$chunks" ]] || echo "sweep_gains: $n_chunks chunks of the $pending to do: $outdir/chunks.txt"
if [[ $pending -gt 0 && $no_run -eq 0 ]]; then
  echo "sweep_gains: running $pending with tiltsim batch on $jobs workers"
  # Exit 1 or 2 when a run failed: each run's code is in batch.status, its stderr in its log; the
  # batch's line naming each failed run is left out here (summary.csv has them all).
  batch_err="$("$tiltsim" batch "$outdir/batch.txt" -j "$jobs" -q --status "$outdir/batch.status" \
                 --logs --keep-going 2>&1 >/dev/null)" || true
  [[ -z "$batch_err" ]] || grep -v '^tiltsim: batch: .*: exit [0-9]* (stderr in ' <<<"$batch_err" >&2 || true
  collect_status
fi

# DIR/summary.csv: keys, exit code, then the run summary fields.
summary_header=""
for ((r = 0; r < total; r++)); do
  f="$outdir/runs/${run_names[$r]}.summary.csv"
  if [[ -f "$f" ]]; then summary_header="$(head -n 1 "$f")"; break; fi
done
n_fields=0
[[ -n "$summary_header" ]] && n_fields=$(awk -F, '{print NF}' <<<"$summary_header")
empty_cells="$(printf ',%.0s' $(seq 1 "$n_fields") 2>/dev/null || true)"
[[ $n_fields -gt 0 ]] || empty_cells=""
{
  header=""
  for k in "${keys[@]}"; do cell "$k"; header+="${header:+,}$C"; done
  printf '%s,exit_code%s\n' "$header" "${summary_header:+,$summary_header}"
  done_runs=0 failed=0 missing=0
  for ((r = 0; r < total; r++)); do
    base="$outdir/runs/${run_names[$r]}"
    IFS=$'\x1f' read -r -a vals <<<"${run_values[$r]}"
    row=""
    for i in "${!keys[@]}"; do cell "${vals[$i]}"; row+="${row:+,}$C"; done
    code=""
    [[ -f "$base.exit" ]] && read -r code <"$base.exit"
    if [[ -n "$summary_header" && -f "$base.summary.csv" && ( "$code" == 0 || "$code" == 1 ) ]]; then
      { read -r _; read -r summary_row; } <"$base.summary.csv"
      printf '%s,%s,%s\n' "$row" "$code" "$summary_row"
    else
      printf '%s,%s%s\n' "$row" "$code" "$empty_cells"
    fi
  done
} >"$outdir/summary.csv.tmp"
mv "$outdir/summary.csv.tmp" "$outdir/summary.csv"

# pending.txt again, now listing what is still incomplete after this invocation.
read_summaries
ok=0 failed=0 incomplete=0
: >"$outdir/pending.txt.tmp"
for ((r = 0; r < total; r++)); do
  base="$outdir/runs/${run_names[$r]}"
  run_state "$r"
  if ! complete_state; then
    incomplete=$((incomplete + 1))
    printf '%s\n' "${run_lines[$r]}" >>"$outdir/pending.txt.tmp"
  elif read -r code <"$base.exit" && [[ "$code" == 0 ]]; then ok=$((ok + 1))
  else failed=$((failed + 1)); fi
done
mv "$outdir/pending.txt.tmp" "$outdir/pending.txt"
echo "sweep_gains: $ok ok, $failed failed (exit code in summary.csv, stderr in runs/*.log)," \
     "$incomplete not complete; $outdir/summary.csv"
[[ $incomplete -eq 0 || $no_run -eq 1 ]] || exit 1
