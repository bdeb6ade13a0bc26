#!/bin/sh
# Regenerates what the kernel's key table (kernel/src/io/keys.cpp) describes:
# workflow/schemas/kernel.schema.yaml, and the reference tables in docs/config.md (between
# the BEGIN/END KEYS markers). The kernel test Keys.GeneratedFilesAreUpToDate fails until
# this has been run after a change to the table.
# usage: kernel/keys_regen.sh [path/to/shearcell]   (default build/bin/shearcell)
set -eu
cd "$(dirname "$0")/.."
bin=${1:-build/bin/shearcell}
"$bin" schema --yaml > workflow/schemas/kernel.schema.yaml
"$bin" schema --markdown > docs/.config-keys.md.tmp
awk -v gen=docs/.config-keys.md.tmp '
  /^<!-- BEGIN KEYS/ { print; while ((getline line < gen) > 0) print line; skip = 1; next }
  /^<!-- END KEYS/ { skip = 0 }
  !skip { print }
' docs/config.md > docs/.config.md.tmp
rm docs/.config-keys.md.tmp
mv docs/.config.md.tmp docs/config.md
echo "regenerated workflow/schemas/kernel.schema.yaml and docs/config.md"
