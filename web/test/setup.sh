#!/usr/bin/env bash
# The browser test's tools: Debian's chromium (apt-get, as root) and playwright-core from
# npm (web/test/package-lock.json). playwright-core drives the system browser: it downloads
# none (no `playwright install`).
set -euo pipefail
cd "$(dirname "$0")"
if [ ! -x "${CHROMIUM:-/usr/bin/chromium}" ]; then
  if [ "$(id -u)" != 0 ]; then
    echo "web/test/setup.sh: needs Debian's chromium (run as root, or apt-get install chromium)" >&2
    exit 1
  fi
  echo "web/test/setup.sh: apt-get install chromium"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium
fi
npm ci --no-audit --no-fund
