#!/usr/bin/env bash
# Rebuilds rbot-symbols.ttf: the glyphs of DejaVu Sans that the lessons need beyond egui's default
# fonts (some Greek, combining accents such as the dot in θ̇, super/subscripts such as ᵀ, arrows,
# mathematical operators, ‖ and the like). Run from this folder; needs Debian's package
# fonts-dejavu-core (or its .deb from `apt-get download`) and fontTools from PyPI.
set -euo pipefail
src=${1:-/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf}
# Only what egui's Ubuntu-Light and Hack lack (Latin, most Greek and ≤ ∞ √ are already there).
unicodes="U+0300-036F,U+0370-03FF,U+1D00-1DBF,U+1E00-1EFF,U+2000-206F,U+2070-209F,U+2100-214F,\
U+2190-21FF,U+2200-22FF,U+2300-23FF,U+25A0-25FF,U+2630-2637,U+2700-2727,U+27C0-27FF"
pyftsubset "$src" --unicodes="$unicodes" --no-hinting --desubroutinize \
  --layout-features='*' --output-file=rbot-symbols.ttf
ls -l rbot-symbols.ttf
