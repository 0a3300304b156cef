#!/usr/bin/env bash
# Installs what vbix needs from Debian 12 (if missing) and builds it.
#   ./setup.sh             release build in build/
#   ./setup.sh --sanitize  AddressSanitizer + UBSan build in build-asan/
set -euo pipefail
cd "$(dirname "$0")"

# slurmctld slurmd slurm-client munge: the test that runs a real single-node
# Slurm (tests/slurm/); parallel: the GNU parallel shard test (tests/cli/shards.sh)
packages=(cmake gcc make pkg-config libncurses-dev liblua5.4-dev gnuplot-nox tmux locales
	slurmctld slurmd slurm-client munge parallel)
missing=()
for p in "${packages[@]}"; do
	dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
	echo "setup: installing ${missing[*]}" >&2
	sudo=""
	[ "$(id -u)" -eq 0 ] || sudo="sudo"
	export DEBIAN_FRONTEND=noninteractive
	$sudo apt-get update -qq
	$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# A comma-decimal locale, so the test "numbers with '.' in any locale" has one
# to run in (tests/cli/outputs.sh fails without it). Idempotent and quiet.
if ! locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
	sudo=""
	[ "$(id -u)" -eq 0 ] || sudo="sudo"
	$sudo localedef -i de_DE -f UTF-8 de_DE.UTF-8 >/dev/null 2>&1 ||
		echo "setup: could not generate the de_DE.UTF-8 locale (the locale test will fail)" >&2
fi

dir=build
opts=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
if [ "${1:-}" = "--sanitize" ]; then
	dir=build-asan
	opts=(-DCMAKE_BUILD_TYPE=Debug -DVBIX_SANITIZE=ON)
fi
cmake -S . -B "$dir" "${opts[@]}" >/dev/null
cmake --build "$dir" -j "$(nproc)" >/dev/null
echo "$dir"
