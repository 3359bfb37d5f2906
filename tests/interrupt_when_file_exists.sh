#!/usr/bin/env bash
# Runs COMMAND... and sends it SIGINT as soon as FILE exists (for dynav's
# batch journal: the batch has begun, so its interrupt handler is in place),
# or after 60 s; exits with the command's status.
#   bash tests/interrupt_when_file_exists.sh FILE COMMAND...
file="$1"
shift
"$@" &
pid=$!
for _ in $(seq 1 1200); do
  [ -e "$file" ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.05
done
kill -INT "$pid" 2>/dev/null
wait "$pid"
