#!/usr/bin/env bash
# Fault tests (issue 12): no run may report success over a broken file.
#   fault_tests.sh PILLOWREF FAILING_WRITE_SO WORKDIR CASE
# CASE is one of the functions below; each prints "PASS: ..." as its last
# line (ctest matches it), exits 1 on a failure and 77 when the machine
# cannot run it (ctest SKIP_RETURN_CODE).
set -u
# Under AddressSanitizer the write shim is preloaded ahead of the ASan
# runtime; ASan's interceptors still run after the shim's (dlsym RTLD_NEXT).
export ASAN_OPTIONS="${ASAN_OPTIONS:-}${ASAN_OPTIONS:+:}verify_asan_link_order=0"
pr=$1
shim=$2
work=$3/$4
case_name=$4
rm -rf "$work"
mkdir -p "$work"
cd "$work"

fail() { echo "FAIL: $*"; exit 1; }
# The directory holds exactly the files named (no output, no temporary).
only() {
  local want got
  want=""
  [ $# -gt 0 ] && want=$(printf '%s\n' "$@" | sort | tr '\n' ' ')
  got=$(ls -A | sort | tr '\n' ' ')
  [ "$got" = "$want" ] || fail "directory holds '$got', expected '$want'"
}
# stderr must be one line naming $1 and containing $2.
one_line() {
  [ "$(wc -l < err.txt)" -eq 1 ] || fail "error is not one line: $(cat err.txt)"
  grep -q -- "$1" err.txt || fail "error does not name $1: $(cat err.txt)"
  grep -q -- "$2" err.txt || fail "error does not say '$2': $(cat err.txt)"
}

# A write that fails part-way (ENOSPC from the LD_PRELOAD shim): exit 1, one
# line, neither the mesh nor the summary, no temporary.
write_failure() {
  for fmt in vtu vtk msh inp; do
    LD_PRELOAD=$shim PILLOW_FAIL_WRITE_AFTER=50000 "$pr" refine --grid 12x12x12 --select box:4:6,4:6,4:6 -q -o "out.$fmt" --summary out.json 2> err.txt
    [ $? -eq 1 ] || fail "exit status is not 1 for .$fmt"
    one_line "out.$fmt" "No space left on device"
    only err.txt
  done
  # The summary's write fails after the mesh was written whole: still neither.
  size=$("$pr" refine --grid 12x12x12 --select box:4:6,4:6,4:6 -q -o probe.vtu && stat -c %s probe.vtu)
  rm -f probe.vtu
  LD_PRELOAD=$shim PILLOW_FAIL_WRITE_AFTER=$((size + 100)) "$pr" refine --grid 12x12x12 --select box:4:6,4:6,4:6 -q -o out.vtu --summary out.json 2> err.txt
  [ $? -eq 1 ] || fail "exit status is not 1 when the summary fails"
  one_line out.json "No space left on device"
  only err.txt
  echo "PASS: a failing write leaves no file, exit 1, one line"
}

# A real full file system: a 256 KiB tmpfs (root and mount(2) needed, else skipped).
full_tmpfs() {
  mkdir small
  mount -t tmpfs -o size=256k tmpfs small 2> /dev/null || { echo "SKIP: cannot mount a tmpfs here"; exit 77; }
  trap 'umount "$work/small"' EXIT
  "$pr" refine --grid 16x16x16 --select sphere:8,8,8,5 --smooth none -q -o small/out.vtu --summary small/out.json 2> err.txt
  [ $? -eq 1 ] || fail "exit status is not 1 on a full tmpfs"
  one_line small/out.vtu "No space left on device"
  [ -z "$(ls -A small)" ] || fail "the full tmpfs holds $(ls -A small)"
  echo "PASS: a full file system leaves no file, exit 1, one line"
}

# kill -9 while the mesh is being written: no file and no temporary.
kill_during_write() {
  for attempt in 1 2 3 4 5; do
    "$pr" refine --grid 48x48x48 --select sphere:24,24,24,12 --smooth none -q -o big.vtu --summary big.json &
    pid=$!
    caught=""
    for _ in $(seq 1 20000); do
      for fd in /proc/$pid/fd/*; do
        target=$(readlink "$fd" 2> /dev/null) || continue
        case "$target" in
          "$work"/*big.vtu*|"$work/#"*)
            if [ "$(stat -L -c %s "$fd" 2> /dev/null || echo 0)" -gt 1000000 ]; then caught=$target; break; fi ;;
        esac
      done
      [ -n "$caught" ] && break
      kill -0 $pid 2> /dev/null || break
      sleep 0.005
    done
    if [ -n "$caught" ]; then
      kill -9 $pid
      wait $pid 2> /dev/null
      only
      echo "PASS: kill -9 while writing ($caught) left no file (attempt $attempt)"
      return 0
    fi
    wait $pid
    rm -f big.vtu big.json
  done
  fail "the write was never caught in progress"
}

# Two runs writing one path at once: the file is exactly one run's output.
concurrent_writers() {
  # Mirror-image selections: the same work, so the two runs write at the same time.
  a="--grid 24x24x24 --select box:2:12,2:12,2:12 --smooth none -q"
  b="--grid 24x24x24 --select box:12:22,12:22,12:22 --smooth none -q"
  "$pr" refine $a -o a.vtu
  "$pr" refine $b -o b.vtu
  cmp -s a.vtu b.vtu && fail "the two runs' outputs are the same file"
  for round in 1 2 3 4 5 6; do
    "$pr" refine $a -o same.vtu &
    p1=$!
    "$pr" refine $b -o same.vtu &
    p2=$!
    wait $p1 || fail "run 1 failed"
    wait $p2 || fail "run 2 failed"
    cmp -s same.vtu a.vtu || cmp -s same.vtu b.vtu || fail "round $round: same.vtu is neither run's output"
    only a.vtu b.vtu same.vtu
  done
  echo "PASS: of two concurrent writers the file is one whole output (6 rounds)"
}

# Under a memory limit: the one-line refusal before any work, or, past the
# estimate, an allocation failure named by its phase; never a file.
memory_limit() {
  if "$pr" --version 2> /dev/null | grep -q sanitize; then echo "SKIP: ulimit -v and the sanitizers do not mix"; exit 77; fi
  (ulimit -v 2000000; "$pr" refine --grid 200x200x200 --select box:0:2,0:2,0:2 --smooth none -o t.vtu 2> err.txt)
  [ $? -eq 1 ] || fail "exit status is not 1 under ulimit -v"
  one_line "needs about" "max-memory"
  only err.txt
  (ulimit -v 600000; "$pr" refine --grid 200x200x200 --select box:0:2,0:2,0:2 --smooth none --max-memory 100G -o t.vtu 2> err.txt)
  [ $? -eq 1 ] || fail "exit status is not 1 when memory runs out"
  one_line "out of memory while" "max-memory"
  only err.txt
  echo "PASS: a memory limit gives a one-line refusal and no file"
}

# Paths: the summary's directory missing, a symlink written through, a
# device or FIFO refused, special and huge inputs refused before reading.
paths() {
  "$pr" refine --grid 6x6 --select box:2:4,2:4 -q -o out.vtu --summary missing/out.json 2> err.txt
  [ $? -eq 1 ] || fail "an unwritable summary did not fail the run"
  one_line missing/out.json "No such file"
  only err.txt
  echo old > real.vtu
  ln -s real.vtu link.vtu
  "$pr" refine --grid 6x6 --select box:2:4,2:4 -q -o link.vtu || fail "writing through a symlink failed"
  [ -L link.vtu ] || fail "the symlink was replaced"
  grep -q VTKFile real.vtu || fail "the symlink's target was not written"
  ln -s /dev/null null.vtu
  "$pr" refine --grid 6x6 --select box:2:4,2:4 -q -o null.vtu 2> err.txt
  [ $? -eq 1 ] || fail "a device as output was accepted"
  one_line null.vtu "character device"
  mkfifo pipe.vtk
  "$pr" check pipe.vtk 2> err.txt
  [ $? -eq 1 ] || fail "a FIFO was read"
  one_line pipe.vtk "FIFO"
  truncate -s 1G sparse.vtk
  timeout 10 "$pr" check sparse.vtk 2> err.txt
  [ $? -eq 1 ] || fail "a 1 GB file of zeros was not refused at once"
  one_line sparse.vtk "not a legacy VTK file"
  rm sparse.vtk
  "$pr" refine --grid 4x4 --nodes . --select box:0:1,0:1 2> err.txt
  [ $? -eq 1 ] || fail "a directory as node file was accepted"
  one_line "is a directory" "node file"
  for k in 0 1 2 3 4 5 6 7 8; do echo "$((k % 3))e300 $((k / 3))e300"; done > huge.txt
  "$pr" refine --grid 2x2 --nodes huge.txt --select box:0:1,0:1 2> err.txt
  [ $? -eq 1 ] || fail "node spacing 1e300 was accepted"
  one_line huge.txt "overflow"
  echo "PASS: unwritable, linked, special, huge and overflowing paths behave as documented"
}

"$case_name"
