// See web_files.h.
#include "web/web_files.h"

#include <emscripten.h>

#include <ctime>
#include <filesystem>
#include <mutex>
#include <utility>

#include "core/input_file.h"
#include "core/user_folders.h"

namespace cglab::web {

namespace {

// The bodies are JavaScript: clang-format would split their === and !==.
// clang-format off
EM_JS(void, page_download, (const char* name, const char* mime, const unsigned char* data, int size), {
  // slice: a copy in a plain ArrayBuffer (a Blob may not be made from the threaded build's shared memory)
  if (typeof Module.cglabDownload === 'function')
    Module.cglabDownload(UTF8ToString(name), UTF8ToString(mime), HEAPU8.slice(data, data + size));
});
EM_JS(void, page_pick_file, (const char* action, const char* accept, const char* folder), {
  if (typeof Module.cglabPickFile === 'function') Module.cglabPickFile(UTF8ToString(action), UTF8ToString(accept), UTF8ToString(folder));
});
// clang-format on

std::mutex g_chosen_mutex;
std::vector<ChosenFile> g_chosen;
std::string g_picking_lab;  // the lab shown when the picker opened

// "config.save" → "config": the words of the action's name that say what is saved.
// The whole file the action just wrote.
std::string file_bytes(const std::string& path) {
  InputFile file = InputFile::open(path);
  std::string bytes(static_cast<std::size_t>(file.size().value_or(0)), '\0');
  bytes.resize(file.read_up_to(bytes.data(), bytes.size()));
  return bytes;
}

std::string saved_thing(const std::string& action) {
  std::string words, word;
  for (const char c : action + ".") {
    if (c != '.' && c != '-' && c != '_') {
      word += c;
      continue;
    }
    if (!word.empty() && word != "save" && word != "as") words += (words.empty() ? "" : "-") + word;
    word.clear();
  }
  return words.empty() ? "file" : words;
}

}  // namespace

void download(const std::string& name, std::string_view bytes, const std::string& mime) {
  page_download(name.c_str(), mime.c_str(), reinterpret_cast<const unsigned char*>(bytes.data()),
                static_cast<int>(bytes.size()));
}

void pick_file(const std::string& lab, const Action& action) {
  std::string accept;
  for (const auto& e : action.extensions) accept += (accept.empty() ? "" : ",") + e;
  g_picking_lab = lab;
  page_pick_file(action.name.c_str(), accept.c_str(), user_files_folder().string().c_str());
}

std::vector<ChosenFile> take_chosen_files() {
  std::lock_guard lock(g_chosen_mutex);
  return std::exchange(g_chosen, {});
}

std::string handle_file_action(const std::string& lab, Controls& controls, const Action& action) {
  if (!action.file_output) {
    pick_file(lab, action);
    return "";
  }
  const std::filesystem::path folder = user_files_folder();
  const std::string extension = action.extensions.empty() ? std::string(".txt") : action.extensions.front();
  const std::filesystem::path path = folder / ("cglab-" + lab + "-" + saved_thing(action.name) + extension);
  try {
    std::filesystem::create_directories(folder);
    controls.invoke(action.name + ":" + path.string());  // the window's chooser runs the same
    download(path.filename().string(), file_bytes(path.string()), "application/octet-stream");
    return "saved " + path.filename().string() + " (your browser's downloads)";
  } catch (const std::exception& e) {
    return e.what();
  }
}

std::string picture_name(const std::string& lab) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "cglab-" + (lab.empty() ? std::string("launcher") : lab) + "-" + stamp + ".png";
}

}  // namespace cglab::web

// index.html, once the chosen file is in the page's file system.
extern "C" EMSCRIPTEN_KEEPALIVE void cglab_web_file_chosen(const char* action, const char* path) {
  std::lock_guard lock(cglab::web::g_chosen_mutex);
  cglab::web::g_chosen.push_back({cglab::web::g_picking_lab, action, path});
}
