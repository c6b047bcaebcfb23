#!/usr/bin/env bash
# Regenerates every picture in book/src/images/ by running, from the top of the checkout, exactly
# the commands the pages print under their pictures ("Rendered by `cargo run ...`"), then copies
# the benchmark charts the speed page shows into book/src/charts/.
# tests/tests/book.rs re-renders each picture at the same settings and compares the pixels.
set -euo pipefail
cd "$(dirname "$0")/.."

commands=$(grep -h '^Rendered by `cargo run --release -p ' book/src/*.md |
  sed -e 's/^Rendered by `//' -e 's/`.*$//')
if [ -z "$commands" ]; then
  echo "no 'Rendered by' commands found in book/src/*.md" >&2
  exit 1
fi

# Build every chapter the pages name in one go (cargo builds them in parallel), then run each.
packages=$(awk '{ print "-p", $5 }' <<<"$commands" | sort -u)
# shellcheck disable=SC2086 # one word per flag and package name
cargo build --release $packages

while read -r -a words; do
  # Run only what the pages promise: a chapter's release binary writing into book/src/images/.
  if [ "${words[*]:0:4}" != "cargo run --release -p" ] || [[ "${words[-1]}" != book/src/images/*.png ]]; then
    echo "refusing to run: ${words[*]}" >&2
    exit 1
  fi
  echo "+ ${words[*]}" >&2
  "${words[@]}"
done <<<"$commands"

# The check page shows the check tool's --diff pictures of images rendered above.
checks=$(grep -h '^Checked by `cargo run --release -p check -- ' book/src/*.md |
  sed -e 's/^Checked by `//' -e 's/`.*$//')
if [ -n "$checks" ]; then
  cargo build --release -p check
  while read -r -a words; do
    if [ "${words[*]:0:6}" != "cargo run --release -p check --" ]; then
      echo "refusing to run: ${words[*]}" >&2
      exit 1
    fi
    echo "+ ${words[*]}" >&2
    # A picture that differs exits 1: that is the point of the page, not a failure.
    "${words[@]}" || [ $? -eq 1 ]
  done <<<"$checks"
fi

# The speed page shows the benchmark charts, copied from where `weekend-bench`'s `chart` writes
# them (`cargo run --release -p weekend-bench --features chart --bin chart`, about 3 minutes).
for chart in book/src/charts/*.png; do
  cp "bench/charts/$(basename "$chart")" "$chart"
done
