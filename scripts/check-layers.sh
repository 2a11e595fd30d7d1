#!/usr/bin/env bash
# The layering of docs/architecture.md ("Enforced layers"), checked on every #include under src/:
# core <- logic libraries <- gl <- labs <- app. CTest runs it as
# Layering.IncludesFollowTheLayers; tests/layering/check_layers_test.sh plants violations in a
# fixture tree to show it catches each rule.
#
#   bash scripts/check-layers.sh [REPO_ROOT] [--allow-list FILE]
#
# Prints every violation as FILE:LINE: what: rule, and exits 1 if there is any. The logic
# libraries are the CMake list CGLAB_LOGIC_LIBRARIES in REPO_ROOT/CMakeLists.txt; which logic
# libraries each may include is what its src/NAME/CMakeLists.txt links (cglab::NAME), so the
# include graph and the link graph are one graph. A known violation still to be fixed is listed,
# with its reason, in the allow-list below; an entry that no longer matches anything fails too,
# so the list only shrinks.
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
allow_list_file=""
while [ $# -gt 0 ]; do
  case "$1" in
    --allow-list) allow_list_file="$2"; shift 2 ;;
    *) root="$(cd "$1" && pwd)"; shift ;;
  esac
done
src="$root/src"

# Known violations, "FILE INCLUDE" (FILE relative to src/), each with its reason; none today (the
# app reaches every lab through the registry). Remove an entry together with its include.
default_allow_list="
"
raw_allow_list="$default_allow_list"
[ -n "$allow_list_file" ] && raw_allow_list="$(cat "$allow_list_file")"
allow_list="$(printf '%s\n' "$raw_allow_list" | sed 's/#.*//; s/^[[:space:]]*//; s/[[:space:]]*$//; /^$/d')"

# gl/ draws plain data: it includes and links only core/ and geometry/ (Mesh, Material, surface
# generators), never a model it would walk — the walk of the helicopter's parts is labs/'
# (labs/model_drawing.h).
gl_may_include="core/ gl/ geometry/"
gl_may_link="core geometry"

# Comments stripped, a CMake file on one line.
cmake_text() { sed 's/#.*//' "$1" | tr '\n' ' '; }

logic_libraries="$(cmake_text "$root/CMakeLists.txt" |
  grep -oE 'set\(CGLAB_LOGIC_LIBRARIES[^)]*\)' | sed -E 's/set\(CGLAB_LOGIC_LIBRARIES//; s/\)//')"
if [ -z "${logic_libraries// /}" ]; then
  echo "check-layers: $root/CMakeLists.txt: no set(CGLAB_LOGIC_LIBRARIES ...)" >&2
  exit 2
fi
is_logic() { [[ " $logic_libraries " == *" $1 "* ]]; }
# The cglab libraries a folder's CMakeLists.txt links (cglab::NAME), one per line.
links_of() { [ -f "$src/$1/CMakeLists.txt" ] || return 0; cmake_text "$src/$1/CMakeLists.txt" | grep -oE 'cglab::[a-z_]+' | sed 's/cglab:://' | sort -u || true; }

violations=0
report() {  # FILE:LINE, message
  echo "$1: $2"
  violations=$((violations + 1))
}

libraries=""
declare -A links  # NAME -> " the cglab libraries src/NAME/CMakeLists.txt links "
for dir in "$src"/*/; do
  name="$(basename "$dir")"
  libraries="$libraries $name"
  links["$name"]=" $(links_of "$name" | tr '\n' ' ') "
  # web/ is the app's browser front-end: the app's layer and rules.
  if ! is_logic "$name" && [[ " gl labs app web " != *" $name "* ]]; then
    report "src/$name" "in no layer: add it to CGLAB_LOGIC_LIBRARIES in CMakeLists.txt (or to gl/labs/app/web here)"
  fi
done
is_library() { [[ " $libraries " == *" $1 "* ]]; }

used_allow_entries=""
declare -A included_libraries  # "LIB DEP" -> 1 where a file of LIB includes DEP/

while IFS= read -r hit; do
  file="${hit%%:*}"
  rest="${hit#*:}"
  line="${rest%%:*}"
  text="${rest#*:}"
  [[ "$text" =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*[\<\"]([^\>\"]+)[\>\"] ]] || continue
  header="${BASH_REMATCH[1]}"
  relative="${file#"$src"/}"
  layer="${relative%%/*}"
  where="src/$relative:$line"
  first="${header%%/*}"
  base="${header##*/}"
  [[ "$header" == */* ]] || first=""

  graphics=false
  [[ " GL GLES2 GLES3 EGL KHR GLFW " == *" $first "* ]] && graphics=true
  imgui=false
  [[ "$base" == imgui* || "$first" == imgui ]] && imgui=true && graphics=true

  target=""
  if [ -n "$first" ] && is_library "$first"; then target="$first"; fi
  [ -n "$target" ] && included_libraries["$layer $target"]=1

  if [[ $'\n'"$allow_list"$'\n' == *$'\n'"$relative $header"$'\n'* ]]; then
    used_allow_entries="$used_allow_entries|$relative $header|"
    continue
  fi

  if is_logic "$layer"; then
    if $graphics; then
      report "$where" "includes <$header>: a logic library never includes GL, EGL, GLFW or ImGui"
    elif [[ "$target" == gl || "$target" == labs || "$target" == app ]]; then
      report "$where" "includes \"$header\": a logic library never includes gl/, labs/ or app/"
    elif [ "$layer" == core ] && [ -n "$target" ] && [ "$target" != core ]; then
      report "$where" "includes \"$header\": core/ includes no other cglab library"
    elif [ -n "$target" ] && [ "$target" != "$layer" ] && [ "$target" != core ] &&
         [[ "${links[$layer]}" != *" $target "* ]]; then
      report "$where" "includes \"$header\": src/$layer/CMakeLists.txt does not link cglab::$target (a logic library includes only core and the libraries it links)"
    fi
  elif [ "$layer" == gl ]; then
    if $imgui; then
      report "$where" "includes <$header>: nothing below labs/ knows about ImGui"
    elif [ -n "$target" ]; then
      allowed=false
      for prefix in $gl_may_include; do
        [[ "$header" == "$prefix"* ]] && allowed=true
      done
      $allowed || report "$where" "includes \"$header\": gl/ includes only $gl_may_include (never labs/, app/ or a model it would walk)"
    fi
  elif [ "$layer" == labs ]; then
    lab_folder=""
    [[ "$relative" =~ ^labs/([^/]+)/ ]] && lab_folder="${BASH_REMATCH[1]}"
    model=false
    [[ "$relative" =~ ^labs/(lab_context|lab_model)\. || "$relative" =~ ^labs/[^/]+/model/ ]] && model=true
    if $model && { $graphics || [ "$target" == gl ]; }; then
      report "$where" "includes \"$header\": a lab model (labs/lab_model.*, labs/lab_context.*, labs/LAB/model/) is GL-free: no GL, EGL, GLFW, ImGui or gl/"
    elif $model && [[ "$header" == labs/* ]] && ! [[ "$header" =~ ^labs/(lab_context|lab_model)\.h$ || "$header" == "labs/$lab_folder/model/"* ]]; then
      report "$where" "includes \"$header\": a lab model includes only labs/lab_model.h, labs/lab_context.h and its own model/ folder"
    elif [ "$target" == app ]; then
      report "$where" "includes \"$header\": labs/ never includes app/"
    elif [[ "$header" =~ ^labs/([^/]+)/ ]] && [ "${BASH_REMATCH[1]}" != "$lab_folder" ]; then
      report "$where" "includes \"$header\": a lab includes only labs/*.h and its own folder, not another lab's"
    fi
  elif [ "$layer" == app ] || [ "$layer" == web ]; then
    if [[ "$header" == labs/*/* ]] && [ "$relative" != app/lab_registry.cpp ]; then
      report "$where" "includes \"$header\": the app knows a concrete lab only through app/lab_registry.cpp (labs/*.h are fine)"
    fi
  fi
done < <(grep -rnE --include='*.h' --include='*.hpp' --include='*.cpp' --include='*.cc' --include='*.inl' \
           '^[[:space:]]*#[[:space:]]*include' "$src" | sort -t: -k1,1 -k2,2n)

# gl/ links nothing but what it may include.
for dep in ${links[gl]:-}; do
  if [[ " $gl_may_link " != *" $dep "* ]]; then
    line="$(grep -n "cglab::$dep" "$src/gl/CMakeLists.txt" | head -1 | cut -d: -f1)"
    report "src/gl/CMakeLists.txt:$line" "links cglab::$dep: gl/ links only cglab::core and cglab::geometry"
  fi
done

# The other direction: a logic library links only what it includes (honest CMake targets).
for name in $libraries; do
  is_logic "$name" || continue
  for dep in ${links[$name]}; do
    [ "$dep" == "$name" ] && continue
    if [ -z "${included_libraries["$name $dep"]:-}" ]; then
      line="$(grep -n "cglab::$dep" "$src/$name/CMakeLists.txt" | head -1 | cut -d: -f1)"
      report "src/$name/CMakeLists.txt:$line" "links cglab::$dep, but no file in src/$name includes $dep/ (link only what you include)"
    fi
  done
done

while IFS= read -r entry; do
  [ -z "$entry" ] && continue
  if [[ "$used_allow_entries" != *"|$entry|"* ]]; then
    report "${allow_list_file:-scripts/check-layers.sh}" "allow-list entry '$entry' matches no include any more: remove it"
  fi
done <<< "$allow_list"

if [ "$violations" -gt 0 ]; then
  echo "check-layers: $violations violation(s) of the layering (docs/architecture.md, \"Enforced layers\")"
  exit 1
fi
echo "check-layers: every include under src/ follows the layers"
