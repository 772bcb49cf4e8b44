#!/bin/sh
# Starts a pvserver on RANKS MPI ranks, lets pvpython connect to it and run client_server.py,
# and stops the server. Usage: run_client_server.sh MPIEXEC PVSERVER PVPYTHON PLUGIN RANKS
set -eu
mpiexec=$1 pvserver=$2 pvpython=$3 plugin=$4 ranks=$5
here=$(dirname "$0")
port=$((20000 + $$ % 20000))
log=$(mktemp)
"$mpiexec" --allow-run-as-root --oversubscribe -np "$ranks" "$pvserver" --server-port="$port" \
  --force-offscreen-rendering >"$log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true; wait $server 2>/dev/null || true; rm -f "$log"' EXIT
for _ in $(seq 1 100); do
  grep -q "Accepting connection" "$log" && break
  kill -0 $server 2>/dev/null || { cat "$log"; exit 1; }
  sleep 0.2
done
grep -q "Accepting connection" "$log" || { echo "pvserver did not start:"; cat "$log"; exit 1; }
"$pvpython" --force-offscreen-rendering "$here/client_server.py" "$port" "$plugin" "$ranks"
