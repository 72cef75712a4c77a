#!/usr/bin/env bash
# Install what the web console's browser tests (tests/daemon/browser/) need: Debian's Chromium
# and ChromeDriver, and Playwright's Python package, which drives that Chromium through
# executable_path. Never `playwright install`: it downloads a browser of its own, and this
# machine (like a robot on a factory network) has no internet beyond the package mirrors.
#
#   scripts/install-browser-test-deps.sh        # as root (CI), or with sudo available
#
# Without these the browser tests skip and say why; everything else runs as before.
set -euo pipefail

PLAYWRIGHT_SPEC="${PLAYWRIGHT_SPEC:-playwright>=1.40,<2}"

as_root() {
    if [ "$(id -u)" -eq 0 ]; then
        "$@"
    elif command -v sudo >/dev/null 2>&1; then
        sudo "$@"
    else
        echo "install-browser-test-deps: need root (or sudo) for: $*" >&2
        return 1
    fi
}

if [ -x /usr/bin/chromium ] && [ -x /usr/bin/chromedriver ]; then
    echo "install-browser-test-deps: chromium and chromedriver are already installed"
else
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver
fi

python -m pip install --quiet "$PLAYWRIGHT_SPEC"

/usr/bin/chromium --version
python -c "import playwright; from importlib.metadata import version; print('playwright', version('playwright'))"
