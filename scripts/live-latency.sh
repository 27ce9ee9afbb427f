#!/bin/bash
# The latency of GET /api/v1/runs/{id} on a real-time run whose trace grows by about 300 lines a
# second (two maneuvers that hand over to each other every step), polled every 50 ms for
# SECONDS (default 20) of wall time: p50, p99 and max over the requests (docs/service.md, "Load").
#
# usage: scripts/live-latency.sh MANOBRA [PORT] [SECONDS]
set -eu
exe=$1
port=${2:-18470}
seconds=${3:-20}
here=$(cd "$(dirname "$0")/.." && pwd)
dir=$(mktemp -d)
trap 'kill $pid 2>/dev/null; wait $pid 2>/dev/null; rm -rf "$dir"' EXIT
"$exe" serve --listen 127.0.0.1:"$port" --root "$here/missions" --maps "$here/maps" \
  --store "$dir/s.db" --token-file "$dir/token" >"$dir/out.txt" 2>&1 &
pid=$!
for _ in $(seq 100); do [ -s "$dir/token" ] && break; sleep 0.1; done
auth="Authorization: Bearer $(cat "$dir/token")"
url=http://127.0.0.1:$port/api/v1/runs
mission='<MMAN=\"a\"> <TTRANS=\"always\" JPM=\"b\" TIME=\"0.01\"> </MMAN>'
mission+=' <MMAN=\"b\"> <TTRANS=\"always\" JPM=\"a\" TIME=\"0.01\"> </MMAN>'
id=$(curl -s -H "$auth" -X POST -d "{\"mission_text\":\"$mission\",\"clock\":\"realtime\",\"until\":$((seconds * 2))}" \
  "$url" | sed -n 's/.*"id":\([0-9]*\).*/\1/p')
[ -n "$id" ] || { echo "the run was not accepted" >&2; exit 1; }
end=$((SECONDS + seconds))
while [ $SECONDS -lt $end ]; do
  curl -s -o /dev/null -w '%{time_total}\n' -H "$auth" "$url/$id" >>"$dir/times"
  sleep 0.05
done
events=$(curl -s -H "$auth" "$url/$id" | sed -n 's/.*"events":\([0-9]*\).*/\1/p')
curl -s -o /dev/null -H "$auth" -X POST "$url/$id/abort"
sort -n "$dir/times" | awk -v ev="$events" '{a[NR] = $1} END {
  printf "%d requests: p50 %.2f ms, p99 %.2f ms, max %.2f ms; the trace had %s lines at the end\n",
         NR, a[int(NR * 0.5)] * 1000, a[int(NR * 0.99)] * 1000, a[NR] * 1000, ev }'
