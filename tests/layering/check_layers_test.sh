#!/usr/bin/env bash
# Tests scripts/check-layers.sh itself: a small fixture tree that follows the
# layers passes; each rule, planted once into a copy of it, fails with that rule at FILE:LINE; the
# allow-list excuses exactly its entries and a stale entry fails.
#
#   bash tests/layering/check_layers_test.sh scripts/check-layers.sh
set -uo pipefail
checker="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0

# The clean fixture: four logic libraries (flight links helicopter and includes it; helicopter and
# gl use geometry's mesh), gl, two labs, app.
make_fixture() {  # DIR
  local d="$1"
  mkdir -p "$d"/src/{core/math,geometry,helicopter,flight,raster,gl,labs/one,labs/two,app/commands}
  echo 'set(CGLAB_LOGIC_LIBRARIES core raster  # comment
        geometry helicopter flight)' > "$d/CMakeLists.txt"
  echo 'cglab_library(core SOURCES a.cpp DEPS PkgConfig::STB)' > "$d/src/core/CMakeLists.txt"
  printf '#include <vector>\n#include "core/math/v.h"\n#include <sys/stat.h>\n' > "$d/src/core/a.h"
  printf '#pragma once\n' > "$d/src/core/math/v.h"
  echo 'cglab_library(geometry SOURCES m.cpp DEPS cglab::core)' > "$d/src/geometry/CMakeLists.txt"
  printf '#include "core/a.h"\n' > "$d/src/geometry/mesh.h"
  echo 'cglab_library(helicopter SOURCES m.cpp DEPS cglab::core cglab::geometry)  # not cglab::flight' > "$d/src/helicopter/CMakeLists.txt"
  printf '#include "core/a.h"\n#include "geometry/mesh.h"\n' > "$d/src/helicopter/model.h"
  echo 'cglab_library(gl SOURCES g.cpp DEPS cglab::core cglab::geometry OpenGL::GL)' > "$d/src/gl/CMakeLists.txt"
  printf 'cglab_library(flight SOURCES f.cpp\n  DEPS cglab::core\n       cglab::helicopter)\n' > "$d/src/flight/CMakeLists.txt"
  printf '#include "flight/f.h"\n#include "helicopter/model.h"\n// #include <GL/gl.h> in a comment is no include\n' > "$d/src/flight/f.cpp"
  printf '#include "core/a.h"\n' > "$d/src/flight/f.h"
  echo 'cglab_library(raster SOURCES r.cpp DEPS cglab::core)' > "$d/src/raster/CMakeLists.txt"
  printf '#include "raster/r.h"\n#include "local.h"\n#include <immintrin.h>\n' > "$d/src/raster/r.cpp"
  printf '#include "core/a.h"\n' > "$d/src/raster/r.h"
  printf '#include <GL/gl.h>\n#include <EGL/egl.h>\n#include "core/a.h"\n#include "geometry/mesh.h"\n' > "$d/src/gl/g.cpp"
  printf '#include "gl/g.h"\n#include "flight/f.h"\n' > "$d/src/labs/lab_view.h"
  printf '#include "labs/lab_view.h"\n#include "labs/one/one_panel.h"\n#include <imgui.h>\n#include "raster/r.h"\n' > "$d/src/labs/one/one_view.h"
  printf '#include "labs/lab_view.h"\n' > "$d/src/labs/two/two_view.h"
  mkdir -p "$d/src/labs/one/model"
  printf '#include "labs/lab_model.h"\n#include "labs/one/model/one_model.h"\n#include "raster/r.h"\n' > "$d/src/labs/one/model/one_model.cpp"
  printf '#include "labs/lab_context.h"\n' > "$d/src/labs/lab_model.h"
  printf '#include "labs/one/one_view.h"\n#include "labs/two/two_view.h"\n' > "$d/src/app/lab_registry.cpp"
  printf '#include "labs/lab_view.h"\n#include "raster/r.h"\n#include <GLFW/glfw3.h>\n' > "$d/src/app/commands/main.cpp"
  : > "$d/empty_allow_list"
}

check() {  # NAME EXPECTED_RC EXPECTED_TEXT DIR [checker args...]; the text may hold two parts, "A|B"
  local name="$1" expected_rc="$2" expected_text="$3" dir="$4"
  shift 4
  local output rc found=true
  output="$(bash "$checker" "$dir" "$@" 2>&1)"
  rc=$?
  [[ "$output" == *"${expected_text%%|*}"* && "$output" == *"${expected_text#*|}"* ]] || found=false
  if [ "$rc" -ne "$expected_rc" ] || ! $found; then
    echo "FAIL $name: expected exit $expected_rc and '$expected_text', got exit $rc:"
    echo "$output" | sed 's/^/    /'
    failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}

# Plants LINE at the end of FILE in a fresh copy of the fixture, runs the checker and expects it to
# fail with TEXT reported at FILE:LINE_NUMBER.
planted() {  # NAME FILE LINE TEXT
  local name="$1" file="$2" line="$3" text="$4"
  local d="$work/$name"
  make_fixture "$d"
  mkdir -p "$(dirname "$d/$file")"
  echo "$line" >> "$d/$file"
  local number
  number="$(wc -l < "$d/$file")"
  check "$name" 1 "$file:$number: |$text" "$d" --allow-list "$d/empty_allow_list"
}

make_fixture "$work/clean"
check CleanTreePasses 0 "every include under src/ follows the layers" "$work/clean" --allow-list "$work/clean/empty_allow_list"

planted LogicIncludesGl src/raster/r.cpp '#include <GL/gl.h>' "a logic library never includes GL, EGL, GLFW or ImGui"
planted LogicIncludesImgui src/flight/f.h '#  include <imgui.h>' "a logic library never includes GL, EGL, GLFW or ImGui"
planted LogicIncludesEgl src/core/a.h '#include <EGL/egl.h>' "a logic library never includes GL, EGL, GLFW or ImGui"
planted LogicIncludesGlLibrary src/raster/r.h '#include "gl/g.h"' "a logic library never includes gl/, labs/ or app/"
planted LogicIncludesLabs src/geometry/mesh.h '#include "labs/lab_view.h"' "a logic library never includes gl/, labs/ or app/"
planted LogicIncludesApp src/flight/f.cpp '#include "app/commands.h"' "a logic library never includes gl/, labs/ or app/"
planted CoreIncludesLogic src/core/a.h '#include "raster/r.h"' "core/ includes no other cglab library"
planted LogicIncludesUnlinked src/raster/r.cpp '#include "helicopter/model.h"' "src/raster/CMakeLists.txt does not link cglab::helicopter"
planted LogicIncludesItsDependent src/helicopter/model.h '#include "flight/f.h"' "src/helicopter/CMakeLists.txt does not link cglab::flight"
planted GlIncludesLabs src/gl/g.h '#include "labs/lab_view.h"' "gl/ includes only"
planted GlIncludesApp src/gl/g.cpp '#include "app/commands.h"' "gl/ includes only"
planted GlWalksTheModel src/gl/g.cpp '#include "helicopter/model.h"' "gl/ includes only"
planted GlIncludesALogicLibrary src/gl/g.cpp '#include "flight/f.h"' "gl/ includes only core/ gl/ geometry/"
planted GlIncludesImgui src/gl/g.cpp '#include <imgui.h>' "nothing below labs/ knows about ImGui"
planted LabsIncludeApp src/labs/one/one_view.h '#include "app/commands.h"' "labs/ never includes app/"
planted LabIncludesAnotherLab src/labs/one/one_view.h '#include "labs/two/two_view.h"' "not another lab's"
planted ModelIncludesGl src/labs/one/model/one_model.cpp '#include <GL/gl.h>' "a lab model (labs/lab_model.*, labs/lab_context.*, labs/LAB/model/) is GL-free"
planted ModelIncludesImgui src/labs/lab_model.h '#include <imgui.h>' "is GL-free"
planted ModelIncludesGlLibrary src/labs/one/model/one_model.cpp '#include "gl/g.h"' "is GL-free"
planted ModelIncludesItsView src/labs/one/model/one_model.cpp '#include "labs/one/one_view.h"' "a lab model includes only labs/lab_model.h, labs/lab_context.h and its own model/ folder"
planted ModelIncludesTheViewInterface src/labs/one/model/one_model.cpp '#include "labs/lab_view.h"' "its own model/ folder"
planted AppIncludesConcreteLab src/app/commands/main.cpp '#include "labs/one/one_view.h"' "only through app/lab_registry.cpp"

# CMake honesty: an include without its link, a link without an include.
d="$work/UnlinkedInclude"; make_fixture "$d"
printf 'cglab_library(flight SOURCES f.cpp DEPS cglab::core)  # cglab::helicopter\n' > "$d/src/flight/CMakeLists.txt"
check UnlinkedInclude 1 'src/flight/f.cpp:2: includes "helicopter/model.h": src/flight/CMakeLists.txt does not link cglab::helicopter' "$d" --allow-list "$d/empty_allow_list"
d="$work/LinkWithoutInclude"; make_fixture "$d"
echo 'cglab_library(raster SOURCES r.cpp DEPS cglab::core cglab::helicopter)' > "$d/src/raster/CMakeLists.txt"
check LinkWithoutInclude 1 "src/raster/CMakeLists.txt:1: links cglab::helicopter, but no file in src/raster includes helicopter/" "$d" --allow-list "$d/empty_allow_list"

# gl/ links nothing but core and geometry.
d="$work/GlLinksALogicLibrary"; make_fixture "$d"
echo 'cglab_library(gl SOURCES g.cpp DEPS cglab::core cglab::geometry cglab::helicopter)' > "$d/src/gl/CMakeLists.txt"
check GlLinksALogicLibrary 1 "src/gl/CMakeLists.txt:1: links cglab::helicopter: gl/ links only cglab::core and cglab::geometry" "$d" --allow-list "$d/empty_allow_list"

# A folder in no layer.
d="$work/FolderInNoLayer"; make_fixture "$d"
mkdir -p "$d/src/newlib" && echo '#include "core/a.h"' > "$d/src/newlib/n.h"
check FolderInNoLayer 1 "src/newlib: in no layer" "$d" --allow-list "$d/empty_allow_list"

# The allow-list excuses its entry (and only it); a stale entry fails.
d="$work/AllowList"; make_fixture "$d"
echo '#include "labs/one/one_view.h"' >> "$d/src/app/commands/main.cpp"
printf '# known, a reason\n  app/commands/main.cpp labs/one/one_view.h  \n' > "$d/allow_list"
check AllowListExcusesItsEntry 0 "follows the layers" "$d" --allow-list "$d/allow_list"
echo '#include "labs/two/two_view.h"' >> "$d/src/app/commands/main.cpp"
check AllowListExcusesOnlyItsEntry 1 'includes "labs/two/two_view.h"' "$d" --allow-list "$d/allow_list"
d="$work/StaleAllowList"; make_fixture "$d"
echo 'app/commands/main.cpp labs/one/one_view.h' > "$d/allow_list"
check StaleAllowListEntryFails 1 "allow-list entry 'app/commands/main.cpp labs/one/one_view.h' matches no include any more" "$d" --allow-list "$d/allow_list"

if [ "$failures" -gt 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "every rule of check-layers.sh caught"
