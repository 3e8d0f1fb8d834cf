#!/usr/bin/env bash
# Builds the demo's two wasm modules (scalar and simd128) into examples/web/www/.
set -euo pipefail
cd "$(dirname "$0")"
rustup target add wasm32-unknown-unknown >/dev/null 2>&1 || true
# The two builds run side by side: each is one codegen unit with LTO (Cargo.toml), so each
# keeps one core busy (one after the other: 85 s and 59 s, on 2 cores).
mkdir -p target
cargo build --release --target wasm32-unknown-unknown --target-dir target/scalar \
    >target/build-scalar.log 2>&1 &
scalar=$!
RUSTFLAGS="-C target-feature=+simd128" \
    cargo build --release --target wasm32-unknown-unknown --target-dir target/simd128 \
    >target/build-simd128.log 2>&1 &
simd128=$!
failed=0
wait "$scalar" || failed=1
echo "=== scalar build"; cat target/build-scalar.log
wait "$simd128" || failed=1
echo "=== simd128 build (RUSTFLAGS=\"-C target-feature=+simd128\")"; cat target/build-simd128.log
[ "$failed" = 0 ] || { echo "build.sh: a build failed (logs above)"; exit 1; }
cp target/scalar/wasm32-unknown-unknown/release/mnoise_web.wasm www/mnoise_scalar.wasm
cp target/simd128/wasm32-unknown-unknown/release/mnoise_web.wasm www/mnoise_simd128.wasm
ls -l www/*.wasm
