# Sourced by the GUI tests: `start_xvfb WxHxDEPTH` starts a private X server
# on a free display and exports DISPLAY once the server accepts connections
# (Xvfb -displayfd writes the display number when it is ready, so there is no
# sleep and no race for a display number); `stop_xvfb` ends it (call it from
# the script's EXIT trap).
start_xvfb() {
    if ! command -v Xvfb >/dev/null; then
        echo "FAIL: Xvfb is not installed (Debian package xvfb, see scripts/install-deps.sh)"
        exit 1
    fi
    local dir
    dir=$(mktemp -d)
    mkfifo "$dir/display"
    Xvfb -displayfd 3 -screen 0 "$1" -nolisten tcp 3>"$dir/display" >/dev/null 2>&1 &
    XVFB_PID=$!
    local n=""
    read -r -t 60 n <"$dir/display" || true
    rm -rf "$dir"
    if [ -z "$n" ]; then
        echo "FAIL: Xvfb did not start"
        exit 1
    fi
    export DISPLAY=":$n"
}

stop_xvfb() {
    if [ -n "${XVFB_PID:-}" ]; then
        kill "$XVFB_PID" 2>/dev/null
        wait "$XVFB_PID" 2>/dev/null
        XVFB_PID=""
    fi
}
