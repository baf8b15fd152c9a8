#!/usr/bin/env bash
# Serves the built app on http://127.0.0.1:8080 (loopback only) with its Content-Security-Policy.
set -euo pipefail
cd "$(dirname "$0")/.."
echo "Keypose Studio: http://127.0.0.1:${PORT:-8080}"
exec npx vite preview --host 127.0.0.1 --port "${PORT:-8080}" --strictPort
