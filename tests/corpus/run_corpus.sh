#!/usr/bin/env bash
# Runs every case of tests/corpus/cases.tsv through graspsim under a memory limit (ulimit -v)
# and a time limit, and checks its exit code and a fragment of its output. Also the special
# files no repository can hold: a directory, /dev/zero, /dev/urandom and a FIFO without a
# writer. Prints each mismatch; exits 1 if there is one.
#   tests/corpus/run_corpus.sh GRASPSIM_BINARY [JOBS]
# With GRASPSIM_SANITIZED=1 (the asan-ubsan build) the memory limit is ASan's hard RSS limit:
# ASan reserves terabytes of address space for its shadow, which any ulimit -v refuses. Any
# sanitizer report fails the case (ASan and UBSan stop the program with exit code 99).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
graspsim="$(realpath "${1:?usage: run_corpus.sh GRASPSIM_BINARY [JOBS]}")"
jobs="${2:-$(nproc)}"
memory_kb=$((4 * 1024 * 1024))  # 4 GiB of address space: the renderer maps about 1 GiB
seconds=60
sanitized="${GRASPSIM_SANITIZED:-0}"
if [[ $sanitized == 1 ]]; then
  export ASAN_OPTIONS="hard_rss_limit_mb=4096:exitcode=99:detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=99${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
fi
tmp="$(mktemp -d /tmp/graspsim-corpus.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT

# One case: FILE COMMAND CODE FRAGMENT; prints "ok" or what went wrong.
run_case() {
  local file="$1" command="$2" code="$3" fragment="$4" out status
  local dir="$tmp/$(echo "$file" | tr '/' '_')"
  local args=(perceive "$file" --out "$dir")
  [[ "$command" == run ]] && args=(run "$file" --oracle --out "$dir")
  [[ "$command" == replay ]] && args=(replay "$file" --verify)
  set +e
  if [[ $sanitized == 1 ]]; then
    out="$(timeout -s KILL "$seconds" "$graspsim" "${args[@]}" 2>&1)"
  else
    out="$( (ulimit -v "$memory_kb"; timeout -s KILL "$seconds" "$graspsim" "${args[@]}") 2>&1)"
  fi
  status=$?
  set -e
  if [[ "$out" == *"Sanitizer"* || "$out" == *"runtime error:"* ]]; then
    echo "FAIL $file: a sanitizer report: $(echo "$out" | grep -m 3 -E 'Sanitizer|runtime error' | head -c 600)"
  elif [[ $status -eq 137 ]]; then
    echo "FAIL $file: killed after ${seconds} s (a hang?)"
  elif [[ $status -ne $code ]]; then
    echo "FAIL $file: exit $status, expected $code: $(echo "$out" | head -c 400)"
  elif [[ "$out" != *"$fragment"* ]]; then
    echo "FAIL $file: output lacks '$fragment': $(echo "$out" | head -c 400)"
  elif [[ $code -eq 2 && "$out" != *"error"* ]]; then
    echo "FAIL $file: exit 2 without an error message"
  else
    echo "ok"
  fi
}
export -f run_case
export graspsim memory_kb seconds tmp sanitized

cd "$here/cases"
mkfifo "$tmp/fifo.pcd"
mkdir "$tmp/dir.pcd" "$tmp/dir.yaml"
{
  grep -v '^#' "$here/cases.tsv"
  printf '%s\tperceive\t2\tnot a regular file (a FIFO)\n' "$tmp/fifo.pcd"
  printf '%s\tperceive\t2\tnot a regular file (a directory)\n' "$tmp/dir.pcd"
  printf '%s\trun\t2\tnot a regular file\n' "$tmp/dir.yaml"
  printf '/dev/zero\tperceive\t2\tunknown input type\n'
  printf '%s\tperceive\t2\tnot a regular file (a device or socket)\n' "$(ln -s /dev/zero "$tmp/zero.pcd"; echo "$tmp/zero.pcd")"
  printf '%s\tperceive\t2\tnot a regular file (a device or socket)\n' "$(ln -s /dev/urandom "$tmp/random.ply"; echo "$tmp/random.ply")"
} > "$tmp/cases"
results="$(tr '\t' '\037' < "$tmp/cases" |
  xargs -P "$jobs" -d '\n' -I{} bash -c 'IFS=$'"'"'\037'"'"' read -r f c e m <<< "$1"; run_case "$f" "$c" "$e" "$m"' _ {})"
total=$(echo "$results" | wc -l)
failed=$(echo "$results" | grep -c '^FAIL' || true)
echo "$results" | grep '^FAIL' || true
echo "corpus: $((total - failed)) of $total cases gave the expected exit code and message"
[[ $failed -eq 0 ]]
