#!/usr/bin/env bash
# Installs what `catoptric bench` needs beyond scripts/setup-deps.sh: POV-Ray 3.7 (Debian 12's
# `povray`, 1:3.7.0.10), the outside ray tracer the report compares against. scripts/setup-deps.sh
# installs it too now (the test suite's POV-Ray cross-check runs in CI); this stays for
# machines set up before that.
# Idempotent: does nothing when povray is already installed.
set -euo pipefail
if dpkg-query -W -f='${Status}' povray 2>/dev/null | grep -q "install ok installed"; then
  echo "setup-bench: povray present ($(dpkg-query -W -f='${Version}' povray))" >&2
  exit 0
fi
echo "setup-bench: installing povray" >&2
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends povray >/dev/null
echo "setup-bench: povray $(dpkg-query -W -f='${Version}' povray) installed" >&2
