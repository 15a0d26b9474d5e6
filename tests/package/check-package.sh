#!/usr/bin/env bash
# Builds the .deb with CPack, unpacks it into a scratch root and uses what it installed: the CLI
# analyses an installed example, the editor runs a shipped script headless and finds its examples
# beside itself, the .desktop file, icon and MIME type are in place, and no binary carries a path
# of the source or build tree.
set -euo pipefail
build="$1"
source="$2"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cpack --config "$build/CPackConfig.cmake" -B "$scratch/package" >"$scratch/cpack.log" 2>&1 || {
  cat "$scratch/cpack.log"
  exit 1
}
deb=$(ls "$scratch"/package/prehensile_*.deb)
echo "package: $(basename "$deb")"
dpkg-deb --info "$deb" | grep -E "Package|Version|Depends|Section"
root="$scratch/root"
dpkg-deb -x "$deb" "$root"
for f in usr/bin/prehensile usr/bin/prehensile-cli usr/share/applications/prehensile.desktop \
  usr/share/icons/hicolor/scalable/apps/prehensile.svg usr/share/mime/packages/prehensile.xml \
  usr/share/prehensile/projects/paper-example.grasp.json usr/share/doc/prehensile/README.md; do
  [ -e "$root/$f" ] || { echo "missing from the package: /$f"; exit 1; }
done
grep -q "MimeType=application/x-prehensile-grasp+json;" "$root/usr/share/applications/prehensile.desktop"
grep -q 'glob pattern="\*.grasp.json"' "$root/usr/share/mime/packages/prehensile.xml"
# The installed CLI on an installed example: the paper's grasp, stable, lambda_1 = 0.006432548 Nm/rad.
out=$("$root/usr/bin/prehensile-cli" analyze "$root/usr/share/prehensile/projects/paper-example.grasp.json")
echo "$out" | grep -q "^verdict: stable" || { echo "$out"; exit 1; }
echo "$out" | grep -q "lambda_1 =  0.006432548" || { echo "$out"; exit 1; }
# The installed editor, headless, on the installed example.
cat >"$scratch/installed.script.json" <<JSON
{"format": "prehensile-script", "version": 1,
 "project": "$root/usr/share/prehensile/projects/paper-example.grasp.json",
 "steps": [{"do": "expect", "verdict": "stable", "grasp_valid": true},
           {"do": "expect", "eigenvalue": 0, "min": 0.0064, "max": 0.0065}]}
JSON
QT_QPA_PLATFORM=offscreen XDG_CONFIG_HOME="$scratch/config" XDG_DATA_HOME="$scratch/data" \
  "$root/usr/bin/prehensile" --headless --script "$scratch/installed.script.json" --output-dir "$scratch/out"
# The installed Python module, when the build made one, on the installed example.
python_dir="$root/usr/lib/python3/dist-packages/prehensile"
if [ -d "$build/python/prehensile" ]; then
  [ -e "$python_dir/__init__.py" ] || { echo "missing from the package: the Python module in $python_dir"; exit 1; }
  PYTHONPATH="$root/usr/lib/python3/dist-packages" /usr/bin/python3 -c "
import prehensile
a = prehensile.analyze(prehensile.load('$root/usr/share/prehensile/projects/paper-example.grasp.json'))
assert a.verdict == 'stable' and abs(a.eigenvalues[0] - 0.006432548) < 1e-9, a
assert prehensile.__file__.startswith('$python_dir'), prehensile.__file__
print('python module ok')"
fi
# No path of the source or build tree in the installed binaries.
for bin in "$root/usr/bin/prehensile" "$root/usr/bin/prehensile-cli" $(ls "$python_dir"/_core*.so 2>/dev/null); do
  for tree in "$source" "$build"; do
    if strings "$bin" | grep -F -q "$tree"; then
      echo "$bin carries the path $tree:"
      strings "$bin" | grep -F "$tree" | head -5
      exit 1
    fi
  done
done
echo "package ok"
