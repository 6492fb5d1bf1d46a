#!/usr/bin/env bash
# Installs the Debian 12 packages hyposcope needs, and only those that are missing.
# Idempotent: when everything is present it prints one line and touches nothing.
# `apt-get update` runs only when something has to be installed.
# --fuzz adds clang and libFuzzer (make fuzz); the normal build and tests do not need them.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev nlohmann-json3-dev
  libpng-dev zlib1g-dev libzstd-dev
  libyaml-cpp-dev libfreetype-dev fonts-dejavu-core
  libimgui-dev libglfw3-dev
  xvfb xauth
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libcpp-httplib-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  chromium nodejs
)
# The web inspector's end-to-end tests need npm too. A Node.js from elsewhere (NodeSource)
# bundles its own npm, which Debian's npm package would conflict with: ask for it only when the
# command is missing.
command -v npm >/dev/null || packages+=(npm)
[[ "${1:-}" == "--fuzz" ]] && packages+=(clang-14 libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "deps: all ${#packages[@]} Debian packages present"
  exit 0
fi

echo "deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "deps: not root and no sudo; install as root: apt-get install ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
