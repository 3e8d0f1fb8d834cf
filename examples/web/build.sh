#!/usr/bin/env bash
# Builds the demo's two wasm modules (scalar and simd128) into examples/web/www/.
set -euo pipefail
cd "$(dirname "$0")"
rustup target add wasm32-unknown-unknown >/dev/null 2>&1 || true
# The two builds run side by side: each is one codegen unit with LTO (Cargo.toml), so each
# keeps one core busy (one after the other: 85 s and 59 s, on 2 cores).
mkdir -p target
# build NAME [VAR=VALUE...]: builds into target/NAME in the background, its log in
# target/build-NAME.log.
build() {
    local name=$1
    shift
    env "$@" cargo build --release --target wasm32-unknown-unknown --target-dir "target/$name" \
        >"target/build-$name.log" 2>&1 &
}
build scalar
scalar=$!
build simd128 RUSTFLAGS="-C target-feature=+simd128"
simd128=$!
failed=0
for name in scalar simd128; do
    wait "${!name}" || failed=1
    echo "=== $name build"
    cat "target/build-$name.log"
done
[ "$failed" = 0 ] || { echo "build.sh: a build failed (logs above)"; exit 1; }
cp target/scalar/wasm32-unknown-unknown/release/mnoise_web.wasm www/mnoise_scalar.wasm
cp target/simd128/wasm32-unknown-unknown/release/mnoise_web.wasm www/mnoise_simd128.wasm
ls -l www/*.wasm
