// See file_chooser_rules.h.
#include "labs/file_chooser_rules.h"

#include <cctype>
#include <system_error>

#include "core/error.h"
#include "core/user_folders.h"

namespace cglab {

namespace fs = std::filesystem;

namespace {

// Why an operation failed, as a person says it.
std::string reason(const std::error_code& code) {
  const auto is = [&code](std::errc e) { return code == std::make_error_condition(e); };
  if (is(std::errc::permission_denied) || is(std::errc::operation_not_permitted)) return "you may not write there";
  if (is(std::errc::read_only_file_system)) return "that disk is read-only";
  if (is(std::errc::no_space_on_device)) return "the disk is full";
  if (is(std::errc::not_a_directory)) return "a part of the path is a file, not a folder";
  if (is(std::errc::no_such_file_or_directory)) return "it does not exist";
  if (is(std::errc::filename_too_long)) return "the name is too long";
  std::string words = code.message();
  if (!words.empty()) words[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(words[0])));
  return words;
}

}  // namespace

bool lists_file(const std::string& name, const std::vector<std::string>& extensions) {
  for (const auto& e : extensions)
    if (name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0) return true;
  return extensions.empty();
}

ChosenPath resolve_typed_path(const fs::path& folder, const std::string& typed, const Action& action) {
  fs::path path;
  if (typed == "~" || typed.rfind("~/", 0) == 0)
    path = fs::path(home_folder()) / typed.substr(typed.size() > 1 ? 2 : 1);
  else
    path = fs::path(typed).is_absolute() ? fs::path(typed) : folder / typed;
  ChosenPath chosen;
  std::error_code ec;
  if (typed.empty() || typed.back() == '/' || typed == "~" || fs::is_directory(path, ec)) {
    chosen.kind = ChosenPath::Kind::folder;
    chosen.path = fs::absolute(path, ec).lexically_normal();
    if (chosen.path.has_relative_path() && chosen.path.filename().empty()) chosen.path = chosen.path.parent_path();
    return chosen;
  }
  if (action.file_output && !lists_file(path.filename().string(), action.extensions)) path += action.extensions.front();
  chosen.path = fs::absolute(path, ec).lexically_normal();
  return chosen;
}

void make_folders_for(const fs::path& file) {
  const fs::path folder = file.parent_path();
  std::error_code ec;
  if (folder.empty() || fs::is_directory(folder, ec)) return;
  // The nearest part of the path that exists says what stands in the way.
  for (fs::path existing = folder; !existing.empty() && existing != existing.root_path();
       existing = existing.parent_path())
    if (fs::exists(existing, ec)) {
      if (!fs::is_directory(existing, ec))
        throw Error("cannot save " + file.string() + ": " + existing.string() + " is a file, not a folder");
      break;
    }
  fs::create_directories(folder, ec);
  if (ec)
    throw Error("cannot save " + file.string() + ": the folder " + folder.string() + " cannot be made (" + reason(ec) +
                ")");
}

std::string describe_failure(const std::exception& error) {
  const auto* fs_error = dynamic_cast<const fs::filesystem_error*>(&error);
  if (!fs_error) return error.what();
  std::string what = "cannot use " + fs_error->path1().string();
  if (fs_error->path1().empty()) what = "the file could not be used";
  return what + ": " + reason(fs_error->code());
}

std::string file_action_report(const Action& action, const fs::path& path) {
  std::string noun = action.label;
  while (!noun.empty() && (noun.back() == '.' || noun.back() == ' ')) noun.pop_back();
  for (const char* verb : {"Save ", "Open ", "Load "})
    if (noun.rfind(verb, 0) == 0) noun = noun.substr(std::string(verb).size());
  if (noun.size() > 3 && noun.compare(noun.size() - 3, 3, " as") == 0) noun.resize(noun.size() - 3);
  if (noun.empty()) noun = "file";
  return (action.file_output ? "saved " + noun + " to " : "opened " + noun + " ") + path.string();
}

}  // namespace cglab
