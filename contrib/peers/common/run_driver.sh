#!/bin/sh
# run_driver.sh CONTACTS.txt DRIVER [ARG...]: the command `suite run --against` runs for a C or
# C++ adapter (klampt_fc, move3d_fc): converts the case with peer_input.py, then replaces itself
# by DRIVER reading the converted contacts on stdin, so that the suite sees the driver's own exit
# status or signal (an abort is "signal 6: Aborted", not a shell's 134). Bad input: exit 2.
set -u
[ $# -ge 2 ] || { echo "usage: run_driver.sh CONTACTS.txt DRIVER [ARG...]" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
input=$("${PYTHON:-/usr/bin/python3}" "$here/peer_input.py" "$1") || exit 2
shift
exec "$@" <<END
$input
END
