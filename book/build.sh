#!/usr/bin/env bash
# Builds the whole book into book/book/: the chapters' pages, and the live parts (the chapters
# and the check compiled to WebAssembly, which the pages run in the reader's browser).
#
# Installs what it needs: the wasm32-unknown-unknown target and mdBook. mdBook only logs a
# missing include (tests/tests/book.rs checks them too), so any warning or error in its log
# fails the build.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  rustup target add wasm32-unknown-unknown
fi
if ! command -v mdbook >/dev/null 2>&1; then
  cargo install mdbook --locked --version 0.5.4 --no-default-features --features search
fi

cargo build --profile web --target wasm32-unknown-unknown -p web
# And again with WebAssembly's 128-bit vectors, which the tree's box test uses (the worker loads
# it where the browser runs them): its own target directory, as the flags differ.
RUSTFLAGS="-C target-feature=+simd128" CARGO_TARGET_DIR=target/web-simd \
  cargo build --profile web --target wasm32-unknown-unknown -p web

log=$(mktemp)
trap 'rm -f "$log"' EXIT
mdbook build book 2>&1 | tee "$log"
if grep -Eiq '\b(warn|warning|error)\b' "$log"; then
  echo "mdbook build book logged warnings or errors (see above)" >&2
  exit 1
fi
# After mdBook, which empties book/book/ as it starts.
cp target/wasm32-unknown-unknown/web/web.wasm book/book/live/weekend.wasm
cp target/web-simd/wasm32-unknown-unknown/web/web.wasm book/book/live/weekend-simd.wasm
echo "built the book: book/book/index.html (serve it: python3 -m http.server -d book/book)"
