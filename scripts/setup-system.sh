#!/usr/bin/env bash
# Installs the Debian packages texgraph needs when any is missing: glslangValidator
# for shader validation, Mesa's EGL/GLES for headless rendering, Chromium for e2e tests.
# As root it runs apt-get; otherwise it prints the exact command and fails. It also
# installs MaterialX's Python library with pip when missing (for the .mtlx test).
set -euo pipefail
# The MaterialX Python library validates exported .mtlx files in the tests (PyPI materialx).
if command -v python3 >/dev/null && ! python3 -c 'import MaterialX' 2>/dev/null; then
  echo "texgraph: installing the MaterialX Python library (python3 -m pip install materialx)" >&2
  python3 -m pip install --quiet 'materialx>=1.39,<1.40' >&2 ||
    echo "texgraph: could not install MaterialX for Python; the .mtlx test fails until 'python3 -m pip install materialx' works (in a virtual environment if pip refuses)" >&2
fi
packages=(glslang-tools libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if ! command -v apt-get >/dev/null; then
  echo "texgraph needs these packages (Debian names): ${missing[*]}; install them with your system's package manager." >&2
  exit 1
fi
cmd="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "texgraph needs these Debian packages: ${missing[*]}" >&2
  echo "Install them with:  sudo sh -c '$cmd'" >&2
  exit 1
fi
echo "texgraph: installing ${missing[*]}" >&2
sh -c "$cmd" >&2
