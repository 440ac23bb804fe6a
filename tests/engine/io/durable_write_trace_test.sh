#!/usr/bin/env bash
# Checks the system calls of engine::writeFileAtomic under strace: each write of table.bin in
# AtomicFile.OverwriteKeepsOnlyTheNewBytes fsyncs the temporary file, renames it over the name
# and then fsyncs the folder (docs/architecture.md). Usage: durable_write_trace_test.sh
# ENGINE_IO_TESTS_BINARY.
set -euo pipefail
bin=$1
command -v strace >/dev/null || { echo "strace not found (scripts/setup.sh installs it)"; exit 1; }
# A container may forbid ptrace: then nothing can be traced, and the test is skipped (exit 77).
strace -o /dev/null true 2>/dev/null || { echo "strace cannot trace here (ptrace denied): skipped"; exit 77; }
# LeakSanitizer cannot run under ptrace and aborts the traced binary at exit; under the sanitizer
# build the leak check is left to the untraced run of the same tests (later flags win).
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
strace -o "$log" -e trace=openat,fsync,rename,renameat,renameat2 "$bin" \
  --gtest_filter=AtomicFile.OverwriteKeepsOnlyTheNewBytes >/dev/null
# A small state machine over the trace: open tmp -> fsync it -> rename -> open folder -> fsync it.
awk '
  /^openat\(.*table\.bin\.tmp\.[0-9]+", O_RDONLY/ { tmpfd = $NF; next }
  /^fsync\(/ {
    fd = $1; sub(/^fsync\(/, "", fd); sub(/\).*/, "", fd)
    if ($NF != "0") next
    if (fd == tmpfd && !renamed) synced = 1
    if (renamed && fd == dirfd) { done++; renamed = 0; synced = 0; tmpfd = dirfd = "" }
    next
  }
  /^rename(at2?)?\(.*table\.bin\.tmp\.[0-9]+".*table\.bin"/ {
    if ($NF != "0") next
    if (!synced) { print "renamed before the temporary file was fsynced: " $0; bad = 1 }
    renamed = 1; next
  }
  /^openat\(.*O_DIRECTORY/ { if (renamed) dirfd = $NF; next }
  END {
    if (bad) exit 1
    if (done != 2) { print "expected 2 writes with a folder fsync after the rename, saw " done + 0; exit 1 }
    print "2 writes: file fsync, rename, folder fsync"
  }
' "$log"
