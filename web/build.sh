#!/usr/bin/env bash
# `make web`: build the playground into web/dist/ (index.html, the .wasm, wasm-bindgen's JS
# glue, the page's own scripts; no CDN, so it works offline from any static file server).
#
# Toolchain (docs/playground.md): rustup's toolchains have no wasm32 standard library here, so
# Debian's rustc-web/cargo-web build std itself for wasm32-unknown-unknown from rust-web-src
# (-Z build-std, allowed by RUSTC_BOOTSTRAP=1), linked by the rust-lld of the rustup toolchain
# or else Debian's wasm-ld (lld). The glue comes from wasm-bindgen-cli at the version of the
# wasm-bindgen crate in Cargo.lock, installed once under $GRASP2D_TOOLS. What is missing is
# installed (apt-get: as root); what is present is reused, so a second run only rebuilds.
set -euo pipefail
cd "$(dirname "$0")/.."

TOOLS=${GRASP2D_TOOLS:-$HOME/.local/share/grasp2d-tools}
TARGET_DIR=${WASM_TARGET_DIR:-$PWD/target/wasm}
OUT=web/dist
DEB_RUSTC=/usr/bin/rustc
DEB_CARGO=/usr/bin/cargo
say() { echo "web/build.sh: $*"; }

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

apt_install() {
  if [ "$(id -u)" != 0 ]; then
    say "needs the Debian packages $* (run make web as root, or apt-get install them)" >&2
    exit 1
  fi
  say "apt-get install $*"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@"
}

# 1. Debian's Rust for the web (rustc and cargo in /usr/bin, std's source for build-std).
missing=()
for p in rustc-web cargo-web rust-web-src; do installed "$p" || missing+=("$p"); done

# 2. The linker: rustup's rust-lld (same LLVM generation as the compiler) or Debian's wasm-ld.
linker=""
for lld in "${RUSTUP_HOME:-$HOME/.rustup}"/toolchains/*/lib/rustlib/x86_64-unknown-linux-gnu/bin/rust-lld; do
  [ -x "$lld" ] && linker=$lld && break
done
if [ -z "$linker" ]; then
  installed lld || missing+=(lld)
  linker=/usr/bin/wasm-ld
fi
[ ${#missing[@]} -eq 0 ] || apt_install "${missing[@]}"

# 3. wasm-bindgen-cli at exactly the version of the wasm-bindgen crate in Cargo.lock (the glue
# and the module's imports must agree).
wb_version=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
wasm_bindgen=$TOOLS/bin/wasm-bindgen
if [ ! -x "$wasm_bindgen" ] || [ "$("$wasm_bindgen" --version)" != "wasm-bindgen $wb_version" ]; then
  say "cargo install wasm-bindgen-cli $wb_version into $TOOLS (once; several minutes)"
  # --locked first (the dependencies it was released with); if the index no longer has one
  # of them (a yanked crate), the newest compatible ones.
  cargo install wasm-bindgen-cli --version "=$wb_version" --locked --root "$TOOLS" || {
    say "--locked failed (above); again with the newest compatible dependencies"
    cargo install wasm-bindgen-cli --version "=$wb_version" --root "$TOOLS"
  }
fi

# 4. The module: the JSON front end for wasm32, size-minded (LTO, one codegen unit, abort on
# panic — the core returns errors and never panics by design).
linker_flags=()
[ "$linker" = /usr/bin/wasm-ld ] && linker_flags=(--config "target.wasm32-unknown-unknown.rustflags=['-Clinker-flavor=wasm-ld']")
say "cargo build (Debian's $("$DEB_RUSTC" --version | cut -d' ' -f1-2), linker $linker)"
env RUSTC="$DEB_RUSTC" RUSTDOC=/usr/bin/rustdoc RUSTC_BOOTSTRAP=1 CARGO_TARGET_DIR="$TARGET_DIR" \
  CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_LINKER="$linker" \
  CARGO_PROFILE_RELEASE_LTO=true CARGO_PROFILE_RELEASE_CODEGEN_UNITS=1 CARGO_PROFILE_RELEASE_PANIC=abort \
  "$DEB_CARGO" build --release --locked -p grasp2d-wasm --target wasm32-unknown-unknown \
  -Z build-std=std,panic_abort "${linker_flags[@]}"

# 5. The glue (an ES module for the browser) and the page.
rm -rf "$OUT"
mkdir -p "$OUT"
"$wasm_bindgen" --target web --no-typescript --out-dir "$OUT" --out-name grasp2d_wasm \
  "$TARGET_DIR/wasm32-unknown-unknown/release/grasp2d_wasm.wasm"
cp web/src/*.html web/src/*.css web/src/*.js "$OUT/"
say "built $OUT: $(du -b "$OUT/grasp2d_wasm_bg.wasm" | cut -f1) bytes of wasm" \
  "($(gzip -9c "$OUT/grasp2d_wasm_bg.wasm" | wc -c) gzipped); serve it, e.g." \
  "python3 -m http.server -d $OUT"
