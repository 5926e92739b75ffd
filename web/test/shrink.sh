#!/usr/bin/env bash
# `make web-screenshots`: the test's screenshots (SRC/*.png) made small for docs/images (DST):
# pngquant's palette (a page of flat colours loses nothing visible). Installs pngquant with
# apt-get (as root) if it is missing.
set -euo pipefail
src=$1
dst=$2
command -v pngquant >/dev/null || {
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends pngquant
}
mkdir -p "$dst"
for f in "$src"/*.png; do
  pngquant --quality 70-95 --speed 1 --strip --force --output "$dst/$(basename "$f")" "$f"
  echo "$dst/$(basename "$f"): $(du -b "$dst/$(basename "$f")" | cut -f1) bytes"
done
