#!/usr/bin/env bash
# package-test.sh BUILD_DIR SOURCE_DIR: build the .deb with cpack from BUILD_DIR, unpack it with
# dpkg -x into a fresh temporary root and check what a user gets:
#  - the declared dependencies (from dpkg-shlibdeps) name the Debian 12 libraries linked;
#  - the file list: the three programs, the models and sample log, the .qm translations, the
#    menu entry, the MIME XML, the icons, the man pages (one per CLI command, from its own
#    help), the bash completion; no static library, header or test program;
#  - the menu entry passes desktop-file-validate, the MIME XML is read by update-mime-database
#    and maps *.rotor.json and *.rotortwin.json to RotorTwin's types;
#  - the installed rotortwin-cli validates the installed model, its completion completes
#    commands and options, the installed rotortwin-bench reads the installed model (a broken
#    copy there makes it fail);
#  - the installed GUI opens the installed model and paints a window;
#  - nothing is written below the install root; settings land in $XDG_CONFIG_HOME;
#  - lintian's findings are printed, and an error (E:) fails the test.
set -euo pipefail
build=$(realpath "$1")
src=$(realpath "$2")
# Always an X server of its own: the window manager and the installed GUI started below would
# otherwise arrive on the display the GUI tests share (ctest runs inside one xvfb-run, two tests
# at a time). There openbox took over the test windows running beside it (reparenting them,
# moving the focus) and, when it quit, left them without focus: CI's ShaftTabGuiTest,
# LogImportGuiTest and NorwegianScreensGuiTest failed each time they ran beside this test.
if [ -z "${ROTORTWIN_PACKAGE_TEST_DISPLAY:-}" ]; then
  ROTORTWIN_PACKAGE_TEST_DISPLAY=1 exec xvfb-run -a -s "-screen 0 1600x1000x24" bash "$0" "$@"
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/rotortwin-package.XXXXXX")
gui=""
cleanup() {
  [ -n "$gui" ] && kill "$gui" 2>/dev/null || true
  [ -n "${wm:-}" ] && kill "$wm" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
ok() { echo "ok: $*"; }

# --- the package -------------------------------------------------------------------------
echo "== cpack -G DEB"
start=$(date +%s)
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/out/rotortwin_*.deb)
echo "package $(basename "$deb"): $(stat -c %s "$deb") bytes, built in $(($(date +%s) - start)) s"
dpkg-deb -f "$deb" Package Version Architecture Installed-Size Depends
depends=$(dpkg-deb -f "$deb" Depends)
# No Qt OpenGL widgets: the 3D views render with VTK's offscreen window on a thread of their own.
for lib in libc6 libstdc++6 libqt6core6 libqt6gui6 libqt6widgets6 libqt6charts6 libqt6svg6 \
  libvtk9.1 libfftw3-double3 libmatio11 libsndfile1; do
  if [[ ",$depends" == *", $lib"* || ",$depends" == *",$lib"* ]]; then ok "depends on $lib"
  else fail "Depends lacks $lib: $depends"; fi
done

# --- the file list -----------------------------------------------------------------------
dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' >"$work/files"
echo "files in the package: $(grep -vc '/$' "$work/files")"
expect=(
  /usr/bin/rotortwin /usr/bin/rotortwin-cli /usr/bin/rotortwin-bench
  /usr/share/rotortwin/models/rk4-thesis.rotor.json
  /usr/share/rotortwin/models/rk4-two-disk.rotor.json
  /usr/share/rotortwin/models/rk4-two-disk-fitted.rotor.json
  /usr/share/rotortwin/models/rk4-unbalance-campaign/runup_bode.csv
  /usr/share/rotortwin/models/rk4-unbalance-campaign/features-train.csv
  /usr/share/rotortwin/models/rk4-unbalance-campaign/LICENSE
  /usr/share/rotortwin/models/rk4-thesis-simulated-sample.csv
  /usr/share/rotortwin/translations/rotortwin_nb.qm
  /usr/share/rotortwin/translations/rotortwin_en.qm
  /usr/share/applications/rotortwin.desktop
  /usr/share/mime/packages/rotortwin.xml
  /usr/share/icons/hicolor/scalable/apps/rotortwin.svg
  /usr/share/icons/hicolor/scalable/mimetypes/application-x-rotortwin-model.svg
  /usr/share/icons/hicolor/scalable/mimetypes/application-x-rotortwin-project.svg
  /usr/share/man/man1/rotortwin.1.gz /usr/share/man/man1/rotortwin-cli.1.gz
  /usr/share/man/man1/rotortwin-bench.1.gz
  /usr/share/bash-completion/completions/rotortwin-cli
  /usr/share/doc/rotortwin/copyright /usr/share/doc/rotortwin/changelog.gz
  /usr/lib/rotortwin/librotortwin_views_vtk.so
  /usr/libexec/rotortwin/rotortwin-mat73-reader
)
for f in "${expect[@]}"; do
  grep -qx "$f" "$work/files" && ok "has $f" || fail "missing $f"
done
# The one library is the 3D view's private module (loaded at run time, src/views/vtk).
# Directory entries (ending in /) are not files: /usr/lib/ and /usr/lib/rotortwin/ hold the module.
if grep -E '\.(a|h|hpp|o)$|/(lib|include)/|Test$|/tests?/' "$work/files" | grep -v '/$' |
  grep -vx /usr/lib/rotortwin/librotortwin_views_vtk.so; then
  fail "static libraries, headers or test programs in the package (above)"
else
  ok "no static library, header or test program"
fi

# --- unpacked into a fresh root ----------------------------------------------------------
root=$work/root
dpkg -x "$deb" "$root"
bin=$root/usr/bin
share=$root/usr/share
# One man page per command, from the installed CLI's own command list.
for name in $("$bin/rotortwin-cli" --list-commands); do
  [ -f "$share/man/man1/rotortwin-cli-$name.1.gz" ] && ok "man page for $name" ||
    fail "no man page rotortwin-cli-$name.1.gz"
done
if command -v man >/dev/null; then
  for page in "$share"/man/man1/*.1.gz; do
    warnings=$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -E UTF-8 -l "$page" 2>&1 >/dev/null || true)
    [ -z "$warnings" ] || fail "man warns on $(basename "$page"): $warnings"
  done
  LC_ALL=C.UTF-8 MANWIDTH=100 man -l "$share/man/man1/rotortwin-cli-modal.1.gz" 2>/dev/null |
    grep -q -- "--speed-rpm" && ok "rotortwin-cli-modal(1) shows --speed-rpm" ||
    fail "rotortwin-cli-modal(1) lacks --speed-rpm"
fi

if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$share/applications/rotortwin.desktop" &&
    ok "desktop-file-validate" || fail "desktop-file-validate"
else
  echo "skip: desktop-file-validate not installed"
fi
if command -v update-mime-database >/dev/null; then
  mkdir -p "$work/mime/packages"
  cp "$share/mime/packages/rotortwin.xml" "$work/mime/packages/"
  update-mime-database "$work/mime" >/dev/null 2>&1
  grep -q ':application/x-rotortwin-model:\*\.rotor\.json' "$work/mime/globs2" &&
    grep -q ':application/x-rotortwin-project:\*\.rotortwin\.json' "$work/mime/globs2" &&
    ok "MIME globs for models and projects" || fail "MIME globs: $(cat "$work/mime/globs2")"
else
  echo "skip: update-mime-database not installed"
fi
grep -q '^MimeType=application/x-rotortwin-model;application/x-rotortwin-project;' \
  "$share/applications/rotortwin.desktop" && ok "menu entry opens both types" ||
  fail "menu entry lacks the MIME types"

# The programs run with a home of their own; nothing may be written below the root.
export HOME=$work/home XDG_CONFIG_HOME=$work/home/config XDG_DATA_HOME=$work/home/data
export XDG_CACHE_HOME=$work/home/cache XDG_STATE_HOME=$work/home/state
mkdir -p "$HOME"
find "$root" -printf '%p %s %T@\n' | sort >"$work/root-before"

"$bin/rotortwin-cli" --version
if "$bin/rotortwin-cli" validate "$share/rotortwin/models/rk4-thesis.rotor.json" >"$work/validate.txt"; then
  ok "installed rotortwin-cli validates the installed model: $(head -1 "$work/validate.txt")"
else
  fail "rotortwin-cli validate on the installed model"
fi

# Bash completion from the installed file.
complete_words() {
  # complete_words WORD... : what the completion offers for the last word.
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$((${#COMP_WORDS[@]} - 1));
           _rotortwin_cli; printf "%s\n" "${COMPREPLY[@]}"' _ \
    "$share/bash-completion/completions/rotortwin-cli" rotortwin-cli "$@"
}
[ "$(complete_words mod)" = modal ] && ok "completion: mod -> modal" ||
  fail "completion of 'mod': $(complete_words mod)"
complete_words modal --spe | grep -qx -- --speed-rpm && ok "completion: modal --spe -> --speed-rpm" ||
  fail "completion of 'modal --spe': $(complete_words modal --spe)"
[ "$(complete_words identify x --method half)" = halfpower ] &&
  ok "completion: identify --method half -> halfpower" ||
  fail "completion of 'identify --method half': $(complete_words identify x --method half)"
for name in $("$bin/rotortwin-cli" --list-commands); do
  grep -q "^        $name)" "$share/bash-completion/completions/rotortwin-cli" ||
    fail "completion lacks $name"
done

# The installed bench reads the installed model: it runs, and fails when that copy is broken.
if "$bin/rotortwin-bench" modal_one_speed_cold >"$work/bench.json" && ! grep -q '"error"' "$work/bench.json"; then
  ok "installed rotortwin-bench runs modal_one_speed_cold"
else
  fail "rotortwin-bench modal_one_speed_cold: $(cat "$work/bench.json")"
fi
model2=$share/rotortwin/models/rk4-two-disk.rotor.json
cp -p "$model2" "$work/model2.saved"
echo '{"broken":' >"$model2"
if "$bin/rotortwin-bench" modal_one_speed_cold >"$work/bench-broken.json" 2>&1; then
  fail "rotortwin-bench did not read the installed model (a broken copy still passed)"
else
  ok "rotortwin-bench reads share/rotortwin/models of its installation"
fi
cp -p "$work/model2.saved" "$model2"
touch -r "$work/model2.saved" "$model2"

# --- the installed GUI -------------------------------------------------------------------
# As on a desktop: a window manager (openbox) when there is one, for focus and the keyboard.
wm=""
if command -v openbox >/dev/null; then
  openbox >/dev/null 2>&1 &
  wm=$!
  sleep 1
fi
# The two-disk model has no sample log beside it: the project stays unmodified, so Ctrl+Q
# quits without asking to save (and the settings are written).
"$bin/rotortwin" --version
"$bin/rotortwin" "$share/rotortwin/models/rk4-two-disk.rotor.json" >"$work/gui.log" 2>&1 &
gui=$!
window=""
for _ in $(seq 1 120); do
  sleep 0.5
  kill -0 "$gui" 2>/dev/null || break
  window=$(xdotool search --onlyvisible --pid "$gui" --name 'RotorTwin' 2>/dev/null | head -1 || true)
  [ -n "$window" ] && break
done
if [ -z "$window" ]; then
  fail "the installed GUI showed no window within 60 s: $(cat "$work/gui.log")"
else
  info=$(xwininfo -id "$window")
  width=$(awk '/Width:/ {print $2}' <<<"$info")
  height=$(awk '/Height:/ {print $2}' <<<"$info")
  name=$(xdotool getwindowname "$window")
  echo "window $window '$name' ${width}x${height}"
  grep -q 'Map State: IsViewable' <<<"$info" && [ "$width" -ge 800 ] && [ "$height" -ge 500 ] &&
    ok "installed GUI window is viewable, ${width}x${height}" || fail "window state: $info"
  if command -v import >/dev/null; then
    # Painted: the window shows more than a few flat colours (charts, text, the 3D view).
    colours=0
    # The screen inside the window's frame (a GL-composited window reads back empty by itself).
    eval "$(xdotool getwindowgeometry --shell "$window")"
    for _ in $(seq 1 60); do
      import -window root -crop "${WIDTH}x${HEIGHT}+${X}+${Y}" "$work/gui.png" 2>/dev/null || true
      colours=$(identify -format %k "$work/gui.png" 2>/dev/null || echo 0)
      [ "${colours:-0}" -gt 200 ] && break
      sleep 1
    done
    [ "${colours:-0}" -gt 200 ] && ok "the window is painted ($colours colours)" ||
      fail "the window looks empty ($colours colours)"
    if [ -n "${ROTORTWIN_PACKAGE_SCREENSHOT:-}" ]; then cp "$work/gui.png" "$ROTORTWIN_PACKAGE_SCREENSHOT"; fi
  fi
  # The title names the model's rotor (its "name" field), so the file argument was opened (the
  # window opens it after its first paint).
  # Qt may replace the window when the 3D view arrives: look it up again by the process.
  for _ in $(seq 1 60); do
    name=""
    for w in $(xdotool search --onlyvisible --pid "$gui" 2>/dev/null || true); do
      n=$(xdotool getwindowname "$w" 2>/dev/null || true)
      if [[ $n == *"RK 4 two-disk"* ]]; then
        name=$n
        window=$w
      fi
    done
    [ -n "$name" ] && break
    sleep 1
  done
  [[ $name == *"RK 4 two-disk"* ]] && ok "window title names the opened model: $name" ||
    fail "window title '$name' does not name the model"
  # Quit with Ctrl+Q as a user does; closing saves the settings.
  xdotool windowactivate "$window" 2>/dev/null || xdotool windowfocus "$window" 2>/dev/null || true
  sleep 0.5
  xdotool key ctrl+q 2>/dev/null || true
  for _ in $(seq 1 20); do
    kill -0 "$gui" 2>/dev/null || break
    sleep 0.5
  done
  if kill -0 "$gui" 2>/dev/null; then
    echo "note: the window did not take Ctrl+Q here; settings check skipped"
    kill "$gui"
  else
    [ -f "$XDG_CONFIG_HOME/RotorTwin/RotorTwin.conf" ] &&
      ok "settings written to \$XDG_CONFIG_HOME/RotorTwin/RotorTwin.conf" ||
      fail "no settings in \$XDG_CONFIG_HOME after closing: $(find "$HOME" -type f)"
  fi
  wait "$gui" 2>/dev/null || true
  gui=""
fi

find "$root" -printf '%p %s %T@\n' | sort >"$work/root-after"
if diff "$work/root-before" "$work/root-after" >"$work/root-diff"; then
  ok "nothing written below the install root"
else
  fail "the programs wrote below the install root: $(cat "$work/root-diff")"
fi
echo "written in the home: $(cd "$HOME" && find . -type f | tr '\n' ' ')"

# --- lintian -----------------------------------------------------------------------------
if command -v lintian >/dev/null; then
  lintian --display-info --tag-display-limit 0 "$deb" >"$work/lintian.txt" 2>&1 || true
  echo "lintian findings: $(wc -l <"$work/lintian.txt")"
  cat "$work/lintian.txt"
  grep -q '^E:' "$work/lintian.txt" && fail "lintian reports errors" || ok "lintian: no error"
else
  echo "skip: lintian not installed"
fi

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "package checks passed"
