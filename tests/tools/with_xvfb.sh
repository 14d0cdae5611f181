#!/usr/bin/env bash
# with_xvfb.sh XVFB COMMAND...: runs COMMAND on an X server of its own and exits with COMMAND's
# status. It replaces xvfb-run in the suite, which failed a passing test twice: `-a` can race the
# previous server for a display, and its clean-up can fail after the command ended ("problem while
# cleaning up temporary directory", exit 5 in place of the command's status). Here the server
# picks a free display itself (-displayfd: it binds the socket, then writes the number), and no
# clean-up step can change the status.
set -u
xvfb=$1; shift
display_file=$(mktemp)
trap 'rm -f "$display_file"' EXIT
"$xvfb" -displayfd 3 -nolisten tcp -screen 0 1280x720x24 3>"$display_file" 2>/dev/null &
server=$!
stop_server() { kill "$server" 2>/dev/null; wait "$server" 2>/dev/null; }
trap 'stop_server; rm -f "$display_file"; exit 143' TERM INT
for _ in $(seq 100); do
  [ "$(wc -l < "$display_file")" -ge 1 ] && break  # the number and its newline: listening
  kill -0 "$server" 2>/dev/null || { echo "with_xvfb.sh: $xvfb did not start" >&2; exit 99; }
  sleep 0.05
done
display=$(head -n 1 "$display_file")
[ -n "$display" ] || { echo "with_xvfb.sh: $xvfb gave no display in 5 s" >&2; stop_server; exit 99; }
DISPLAY=":$display" "$@"
status=$?
stop_server
exit "$status"
