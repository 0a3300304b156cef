#!/usr/bin/env bash
# Sets vbix up and runs the main job: the explorer on the default preset on a
# terminal, or a batch run of the default preset (text report) without one.
set -euo pipefail
cd "$(dirname "$0")"
dir=$(./setup.sh | tail -n 1)
if [ -t 0 ] && [ -t 1 ]; then
	exec "$dir/vbix" tui "$@"
fi
exec "$dir/vbix" run "$@"
