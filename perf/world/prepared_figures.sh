#!/bin/bash
# The prepared-map figures of docs/world.md, on the generated 200 x 170 x 10 m hall at 0.2 m:
# cold and warm `manobra run` of a one-leg goto, the memory of N runs at once on one prepared
# map, and a batch of 20 such runs with -j 2, warm and cold. Prints the load average with each.
#
#   perf/world/prepared_figures.sh [MANOBRA] [WORK_DIR] [PROCESSES]
#
# MANOBRA defaults to build/cli/manobra, WORK_DIR to a fresh temporary directory, PROCESSES to 4.
set -euo pipefail
bin=$(realpath "${1:-build/cli/manobra}")
work=${2:-$(mktemp -d)}
n=${3:-4}
mkdir -p "$work"
cd "$work"
load() { cut -d' ' -f1-3 /proc/loadavg; }

"$bin" map generate warehouse --out big.bt --resolution 0.2 --size 200,170,10 >/dev/null
printf '<MMAN="a">\n<MAC="goto" TARGET="aisle_1_start"></MAC>\n<TTRANS="done" JPM="END">\n</MMAN>\n' \
  >goto.mis
printf '%s\n' '<MMAN="a">' '<MAC="goto" X="101" Y="9" Z="1.5"></MAC>' '<TTRANS="done" JPM="b">' \
  '</MMAN>' '<MMAN="b">' '<MAC="wait" DURATION="6"></MAC>' '<TTRANS="done" JPM="END">' \
  '</MMAN>' >hold.mis
cat >b20.yaml <<'EOF'
cases:
  - name: goto
    mission: goto.mis
    map: big.bt
    seeds: "1..20"
    wall_limit: 900
    expect:
      result: completed
EOF

echo "cold run (--no-cache), load $(load):"
/usr/bin/time -f "  wall %e s, cpu %U+%S s, max RSS %M KB" "$bin" run goto.mis --map big.bt \
  --no-cache 2>&1 | grep -E "load time|wall|cpu"
echo "map prepare, load $(load):"
"$bin" map prepare big.bt --cache cache
for i in 1 2 3; do
  echo "warm run $i, load $(load):"
  /usr/bin/time -f "  wall %e s, cpu %U+%S s, max RSS %M KB" "$bin" run goto.mis --map big.bt \
    --cache cache 2>&1 | grep -E "load time|wall|cpu"
done

echo "$n warm runs at once (memory 4 s in), load $(load):"
pids=()
for i in $(seq 1 "$n"); do
  "$bin" run hold.mis --realtime --map big.bt --cache cache -q --log "h$i.log" >/dev/null 2>&1 &
  pids+=($!)
done
sleep 4
for p in "${pids[@]}"; do
  awk '/^Rss:/{r=$2}/^Pss:/{s=$2}/^Private_Clean:/{c=$2}/^Private_Dirty:/{d=$2}
       END{printf "  Rss %d MB, Pss %d MB, private %d MB\n", r/1024, s/1024, (c+d)/1024}' \
    "/proc/$p/smaps_rollup"
done
wait

echo "batch of 20, -j 2, warm cache, load $(load):"
/usr/bin/time -f "  cpu %U+%S s" "$bin" batch b20.yaml -j 2 --out out-warm --cache cache 2>&1 |
  grep -E "wall time|cpu"
echo "batch of 20, -j 2, cold cache, load $(load):"
/usr/bin/time -f "  cpu %U+%S s" "$bin" batch b20.yaml -j 2 --out out-cold --cache cache-cold 2>&1 |
  grep -E "wall time|cpu"
echo "batch of 20, -j 2, --no-cache, load $(load):"
/usr/bin/time -f "  cpu %U+%S s" "$bin" batch b20.yaml -j 2 --out out-none --no-cache 2>&1 |
  grep -E "wall time|cpu"
echo "load at the end $(load)"
