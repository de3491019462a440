#!/usr/bin/env bash
# Installs everything ShapeGrasp needs on Debian 12 / Python 3.11 into ./.venv:
#   - Debian packages: libusb (open3d), Mesa's lavapipe Vulkan driver >= 24.3 from
#     bookworm-backports (SAPIEN's camera on a machine without a GPU), Vulkan loader.
#   - Python packages: this repo (editable) with its test extras.
# Idempotent: a second run checks and skips what is already in place.
set -euo pipefail
cd "$(dirname "$0")/.."

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

mesa_version() { dpkg-query -W -f='${Version}' mesa-vulkan-drivers 2>/dev/null || true; }

need_apt=0
for pkg in libusb-1.0-0 libvulkan1 libgomp1 libegl1; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || need_apt=1
done
mv="$(mesa_version)"
if [ -z "$mv" ] || dpkg --compare-versions "$mv" lt 24.3; then need_apt=1; fi

if [ "$need_apt" -eq 1 ]; then
  . /etc/os-release
  codename="${VERSION_CODENAME:-bookworm}"
  if [ "$codename" = "bookworm" ]; then
    # Add the backports suite to the machine's own Debian source entry (its mirror stays its own).
    if [ -f /etc/apt/sources.list.d/debian.sources ]; then
      if ! grep -qE "^Suites:.*${codename}-backports" /etc/apt/sources.list.d/debian.sources; then
        $SUDO sed -i -E "/^Suites:.*\b${codename}-updates\b/{/${codename}-backports/!s/\$/ ${codename}-backports/}" \
          /etc/apt/sources.list.d/debian.sources
      fi
    elif [ -f /etc/apt/sources.list ] && ! grep -q "${codename}-backports" /etc/apt/sources.list; then
      line=$(grep -E "^deb .* ${codename} " /etc/apt/sources.list | head -n1 || true)
      if [ -n "$line" ]; then
        echo "$line" | sed -E "s/ ${codename} / ${codename}-backports /" | $SUDO tee -a /etc/apt/sources.list >/dev/null
      fi
    fi
    target=(-t "${codename}-backports")
  else
    target=()
  fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
    libusb-1.0-0 libgomp1 libegl1 libvulkan1 >/dev/null
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
    "${target[@]}" mesa-vulkan-drivers >/dev/null
  echo "setup: Debian packages installed (mesa-vulkan-drivers $(mesa_version))"
fi

if [ ! -x .venv/bin/python ]; then
  python3 -c 'import sys; sys.exit(sys.version_info < (3, 10))' \
    || { echo "setup: Python >= 3.10 is needed (python3 is $(python3 --version 2>&1))" >&2; exit 1; }
  if ! python3 -c 'import venv, ensurepip' 2>/dev/null; then  # Debian's python3 without venv
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq python3-venv >/dev/null
  fi
  python3 -m venv .venv
fi
PY=.venv/bin/python
stamp=.venv/.shapegrasp-installed
if [ ! -f "$stamp" ] || [ pyproject.toml -nt "$stamp" ] || [ setup.py -nt "$stamp" ]; then
  $PY -m pip install -q --upgrade pip
  $PY -m pip install -q -e ".[dev,cluster]" -c scripts/constraints.txt
  # sapien pulls in opencv-python (the GUI build, needs libGL); both wheels write cv2/.
  # Reinstall the headless build last so its files win.
  cvver=$($PY -c "import importlib.metadata as m; print(m.version('opencv-python-headless'))")
  $PY -m pip install -q --force-reinstall --no-deps "opencv-python-headless==${cvver}"
  touch "$stamp"
  echo "setup: Python packages installed into .venv"
else
  echo "setup: .venv is up to date"
fi

if [ "${1:-}" != "--no-run" ]; then
  echo "setup: running the bundled sample (python -m shapegrasp)"
  .venv/bin/python -m shapegrasp
fi
