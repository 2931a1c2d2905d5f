#!/usr/bin/env bash
# Installs what `catoptric bench` needs beyond scripts/setup-deps.sh: POV-Ray 3.7 (Debian 12's
# `povray`, 1:3.7.0.10), the outside ray tracer the report compares against. Kept out of the main
# set-up so the test suite and CI never depend on it (tests/pov/ skip without it).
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
