#!/usr/bin/env bash
# Renders the hand-drawn fragmesh.svg into the PNG sizes the hicolor icon theme uses.
# Needs rsvg-convert (apt: librsvg2-bin) or ImageMagick's convert. Run after editing the SVG.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
for s in 16 22 24 32 48 64 128 256; do
  out=$here/fragmesh-$s.png
  if command -v rsvg-convert >/dev/null; then
    rsvg-convert -w "$s" -h "$s" "$here/fragmesh.svg" -o "$out"
  else
    convert -background none -density 384 "$here/fragmesh.svg" -resize "${s}x$s" "$out"
  fi
  # Drop metadata chunks (timestamps) so a re-render of an unchanged SVG leaves git clean.
  if command -v convert >/dev/null; then convert "$out" -strip "$out"; fi
done
