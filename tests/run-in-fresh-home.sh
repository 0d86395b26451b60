#!/bin/sh
# run-in-fresh-home.sh DIR PROGRAM [ARGS...]: runs one test with HOME set to DIR, emptied first.
#
# Every test gets a home of its own: the settings Qt's test mode keeps (~/.qttest: window and
# dock layout, language, recent files) and the recovery files would otherwise be shared by the
# tests ctest runs side by side and by earlier runs on the same machine, and a test could see
# the state another one left. exec: ctest's timeout stops the test itself.
set -eu
home=$1
shift
rm -rf "$home"
mkdir -p "$home/run"
chmod 700 "$home" "$home/run"
HOME=$home
XDG_RUNTIME_DIR=$home/run
export HOME XDG_RUNTIME_DIR
unset XDG_CONFIG_HOME XDG_DATA_HOME XDG_CACHE_HOME XDG_STATE_HOME
exec "$@"
