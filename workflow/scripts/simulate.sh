#!/bin/bash
# simulate.sh KERNEL CONFIG OUT: one kernel run, resumed from its checkpoint when it can be.
#
# The kernel checkpoints to OUT.ckpt (+ OUT.ckpt.data) while it runs; a killed job leaves them
# behind. A checkpoint is resumed only if it was written by this very kernel binary (its
# SHA-256 is kept in OUT.ckpt.kernel: a rebuilt kernel must not finish an old one's run) and
# the kernel accepts it; the kernel refuses a checkpoint of another config (exit 2) or a
# damaged one (exit 4), and the run then starts afresh. A resumed run's file is byte-identical
# to an uninterrupted one's.
#
# The kernel ends with the workflow that started it: if that Snakemake process is gone (killed,
# or its node lost) the kernel is interrupted (it checkpoints and exits 130), and a signal sent
# to this job is passed on to the kernel. So a killed workflow leaves a checkpoint, never a
# kernel running on without it.
set -u
kernel=$1 config=$2 out=$3
stamp="$out.ckpt.kernel"
build=$(sha256sum "$kernel" | cut -d' ' -f1)

# the Snakemake process this job belongs to, when it runs on this machine (none on a cluster node)
workflow_pid=""
p=$PPID
while [ "${p:-0}" -gt 1 ]; do
  if tr '\0' ' ' < "/proc/$p/cmdline" 2>/dev/null | grep -q snakemake; then workflow_pid=$p; break; fi
  p=$(ps -o ppid= -p "$p" 2>/dev/null | tr -d ' ')
done

run_kernel() {
  "$kernel" run "$config" -o "$out" "$@" &
  local kpid=$! watcher="" rc
  trap 'kill -TERM "$kpid" 2>/dev/null' TERM INT HUP
  if [ -n "$workflow_pid" ]; then
    ( while kill -0 "$kpid" 2>/dev/null; do
        if ! kill -0 "$workflow_pid" 2>/dev/null; then kill -INT "$kpid" 2>/dev/null; break; fi
        sleep 1
      done ) &
    watcher=$!
  fi
  # wait returns early when a trapped signal arrives; the kernel is waited for until it is gone
  while true; do
    wait "$kpid"
    rc=$?
    kill -0 "$kpid" 2>/dev/null || break
  done
  trap - TERM INT HUP
  [ -n "$watcher" ] && kill "$watcher" 2>/dev/null
  return "$rc"
}

if [ -e "$out.ckpt" ]; then
  if [ -e "$stamp" ] && [ "$(cat "$stamp")" = "$build" ]; then
    echo "simulate: resuming from $out.ckpt" >&2
    run_kernel --resume
    rc=$?
    if [ "$rc" -ne 2 ] && [ "$rc" -ne 4 ]; then
      [ "$rc" -eq 0 ] && rm -f "$stamp"
      exit "$rc"
    fi
    echo "simulate: the kernel refused $out.ckpt (exit $rc, above): starting afresh" >&2
  else
    echo "simulate: $out.ckpt was written by another kernel build: starting afresh" >&2
  fi
fi
rm -f "$out.ckpt" "$out.ckpt.data"
echo "$build" > "$stamp"
run_kernel
rc=$?
[ "$rc" -eq 0 ] && rm -f "$stamp"
exit "$rc"
