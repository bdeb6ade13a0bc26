#!/bin/bash
# simulate.sh KERNEL CONFIG OUT: one kernel run, resumed from its checkpoint when it can be.
#
# The kernel checkpoints to OUT.ckpt (+ OUT.ckpt.data) while it runs; a killed job leaves them
# behind. A checkpoint is resumed only if it was written by this very kernel binary (its
# SHA-256 is kept in OUT.ckpt.kernel: a rebuilt kernel must not finish an old one's run) and
# the kernel accepts it; the kernel refuses a checkpoint of another config (exit 2) or a
# damaged one (exit 4), and the run then starts afresh. A resumed run's file is byte-identical
# to an uninterrupted one's.
set -u
kernel=$1 config=$2 out=$3
stamp="$out.ckpt.kernel"
build=$(sha256sum "$kernel" | cut -d' ' -f1)
if [ -e "$out.ckpt" ]; then
  if [ -e "$stamp" ] && [ "$(cat "$stamp")" = "$build" ]; then
    echo "simulate: resuming from $out.ckpt" >&2
    "$kernel" run "$config" -o "$out" --resume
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
"$kernel" run "$config" -o "$out"
rc=$?
[ "$rc" -eq 0 ] && rm -f "$stamp"
exit "$rc"
