#!/usr/bin/env bash
# Fails when a file under src/ includes a header from a layer above its own (issue 11). The
# layers, bottom to top, and what each may include:
#   rig      rig
#   io       rig io
#   render   rig render
#   session  rig io render session
#   ui       rig io render session ui
#   app      everything
# Only quoted project includes ("layer/file.h") are checked; system headers are the CMake
# targets' business. Usage: scripts/check_layers.sh
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A allowed=(
  [rig]="rig"
  [io]="rig io"
  [render]="rig render"
  [session]="rig io render session"
  [ui]="rig io render session ui"
  [app]="rig io render session ui app"
)
bad=0
checked=0
while IFS= read -r file; do
  layer=${file#src/}
  layer=${layer%%/*}
  [ -n "${allowed[$layer]+set}" ] || { echo "layers: $file is in no known layer" >&2; bad=1; continue; }
  while IFS= read -r line; do
    included=$(sed -E 's/^#include "([^"/]+)\/.*/\1/' <<<"$line")
    [ "$included" = "$line" ] && continue  # not "layer/..."
    case " ${allowed[$layer]} " in
      *" $included "*) ;;
      *) echo "layers: $file includes $included/ from above its layer ($layer): ${line}" >&2; bad=1 ;;
    esac
  done < <(grep -E '^#include "' "$file" || true)
  checked=$((checked + 1))
done < <(git ls-files 'src/*.h' 'src/*.cpp')
[ "$bad" -eq 0 ] || exit 1
echo "layers: $checked files include only from their own layer or below"
