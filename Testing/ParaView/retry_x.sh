#!/bin/sh
# Runs a ParaView command (pvpython, pvbatch, mpiexec pvbatch) and runs it
# again, up to 3 times in all, only when ParaView could not open its X
# connection ("bad X server connection"): on the shared CI VM under load
# pvbatch's XOpenDisplay fails now and then (about one start in three,
# measured 2026-12-17) on a server that serves the next start. A try that
# runs past 45 s is a hang (each passes in under 10 s; the two MPI ranks hung
# in MPI_Barrier now and then on the loaded 2-core VM) and is started again
# too. Any other failure is reported at once, with the command's output and
# exit status.
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for try in 1 2 3; do
  timeout -k 5 45 "$@" > "$log" 2>&1
  status=$?
  if [ $status -eq 124 ] || [ $status -eq 137 ]; then
    echo "retry_x.sh: try $try: no answer in 45 s (a hang); starting again" >&2
    continue
  fi
  if ! grep -q "bad X server connection" "$log"; then
    cat "$log"
    exit $status
  fi
  echo "retry_x.sh: try $try: ParaView could not connect to the X server; starting again" >&2
done
cat "$log"
exit $status
