// The panel's file chooser (labs/file_chooser.cpp, labs/file_chooser_rules.h): its rules checked
// alone — where a typed path leads, a failure in words, the sentence a save ends with — and the
// dialog itself driven through Dear ImGui with no window and no GL (typed characters, Enter):
// typing replaces the proposed name, a failure wraps inside the dialog,
// a save reports its path, Esc's close_open_popups() closes the dialog.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/controls.h"
#include "core/data_paths.h"
#include "labs/file_chooser_rules.h"
#include "labs/panel.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cglab-chooser-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Action save_action() {
  Action a;
  a.name = "config.save";
  a.label = "Save config as...";
  a.file_output = true;
  a.extensions = {".config"};
  return a;
}

TEST(FileChooserRules, ATypedPathIsAbsoluteOrInsideTheFolderShown) {
  const Action save = save_action();
  const fs::path folder = scratch("rules");
  EXPECT_EQ(resolve_typed_path(folder, "x", save).path, folder / "x.config");  // the extension added
  EXPECT_EQ(resolve_typed_path(folder, "sub/y.config", save).path, folder / "sub" / "y.config");
  const ChosenPath absolute = resolve_typed_path(folder, "/tmp/elsewhere/z.config", save);
  EXPECT_EQ(absolute.kind, ChosenPath::Kind::file);
  EXPECT_EQ(absolute.path, fs::path("/tmp/elsewhere/z.config"));
  fs::create_directories(folder / "existing");
  EXPECT_EQ(resolve_typed_path(folder, "existing", save).kind, ChosenPath::Kind::folder);
  const ChosenPath typed_folder = resolve_typed_path(folder, "/tmp/new-folder/", save);
  EXPECT_EQ(typed_folder.kind, ChosenPath::Kind::folder);
  EXPECT_EQ(typed_folder.path, fs::path("/tmp/new-folder"));
  Action open = save;
  open.file_output = false, open.file_input = true;
  EXPECT_EQ(resolve_typed_path(folder, "x", open).path, folder / "x") << "an open takes the name as typed";
}

TEST(FileChooserRules, AFolderThatCannotBeMadeIsSaidInWords) {
  const fs::path folder = scratch("blocked");
  std::ofstream(folder / "notes") << "a file where a folder would go\n";
  const fs::path target = folder / "notes" / "sub" / "x.config";
  try {
    make_folders_for(target);
    FAIL() << "made a folder below a file";
  } catch (const std::exception& e) {
    const std::string said = e.what();
    EXPECT_EQ(said, "cannot save " + target.string() + ": " + (folder / "notes").string() + " is a file, not a folder");
  }
  make_folders_for(folder / "a" / "b" / "y.config");
  EXPECT_TRUE(fs::is_directory(folder / "a" / "b"));
  // The standard library's own error, reworded.
  const fs::filesystem_error denied("cannot create directories", "/root/x",
                                    std::make_error_code(std::errc::permission_denied));
  EXPECT_EQ(describe_failure(denied), "cannot use /root/x: you may not write there");
  EXPECT_EQ(describe_failure(std::runtime_error("x.config:3: unknown key 'foo'")), "x.config:3: unknown key 'foo'");
}

TEST(FileChooserRules, ASaveAndAnOpenSayWhatTheyDidWithThePath) {
  EXPECT_EQ(file_action_report(save_action(), "/home/ana/cglab/x.config"), "saved config to /home/ana/cglab/x.config");
  Action open;
  open.name = "open-scene", open.label = "Open scene...", open.file_input = true;
  EXPECT_EQ(file_action_report(open, "/s/glass.scene"), "opened scene /s/glass.scene");
  Action curve;
  curve.name = "curve.save", curve.label = "Save curve as...", curve.file_output = true;
  EXPECT_EQ(file_action_report(curve, "/c/a.curve"), "saved curve to /c/a.curve");
}

// Dear ImGui with no platform and no renderer: frames are built and thrown away, input is set by hand.
class ChooserDialog : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(800, 600);
    io.DeltaTime = 1.0f / 60.0f;
    io.KeyMap[ImGuiKey_Enter] = 1;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    controls_
        .action_with_argument("config.save", "PATH", "write the config",
                              [this](std::string_view path) {
                                if (fail_with_.empty())
                                  saved_.emplace_back(path);
                                else
                                  throw std::runtime_error(fail_with_);
                              })
        .writes_file()
        .file_chooser({".config"})
        .labelled("Save config as...");
    controls_.chooser("choose-config", "k", "config.save");
    set_panel_item_log(&items_);
  }
  void TearDown() override {
    set_panel_item_log(nullptr);
    take_file_chooser_report();
    ImGui::DestroyContext();
  }

  // One frame of a panel holding the chooser; `during` runs inside it, before the chooser.
  template <typename During> void frame(During&& during) {
    items_.clear();
    ImGui::NewFrame();
    ImGui::Begin("panel");
    during();
    draw_file_chooser(controls_, paths_);
    ImGui::End();
    ImGui::Render();
  }
  void frame() {
    frame([] {});
  }
  void type(const std::string& text) {
    frame();  // a person types frames after the last key, when the field has taken the keyboard
    for (char c : text) ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
    frame();
  }
  void enter() {
    ImGui::GetIO().KeysDown[1] = true;
    frame();
    ImGui::GetIO().KeysDown[1] = false;
    frame();
  }
  bool dialog_open() const { return ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId); }
  void open_dialog() {
    controls_.invoke("choose-config");
    frame();
    frame();
    ASSERT_TRUE(dialog_open());
  }

  Controls controls_;
  DataPaths paths_;
  std::vector<PanelItem> items_;
  std::vector<std::string> saved_;
  std::string fail_with_;
};

TEST_F(ChooserDialog, TypingAPathReplacesTheProposedNameAndTheSaveSaysWhere) {
  const fs::path first = scratch("first"), second = scratch("second");
  open_dialog();
  type((first / "second.config").string());
  enter();
  ASSERT_EQ(saved_, std::vector<std::string>{(first / "second.config").string()});
  EXPECT_FALSE(dialog_open());
  EXPECT_EQ(take_file_chooser_report(), "saved config to " + (first / "second.config").string());
  EXPECT_EQ(take_file_chooser_report(), "") << "said once";
  // Opened again it proposes the last name; a typed path replaces it (it was appended to it).
  open_dialog();
  type((second / "third").string());
  enter();
  ASSERT_EQ(saved_.size(), 2u);
  EXPECT_EQ(saved_[1], (second / "third.config").string());
}

TEST_F(ChooserDialog, ATypedFolderIsEnteredAndAFailureWrapsInsideTheDialog) {
  const fs::path folder = scratch("wrap");
  open_dialog();
  type(folder.string() + "/");
  enter();
  EXPECT_TRUE(dialog_open()) << "a folder is gone into, not saved as a file";
  EXPECT_TRUE(saved_.empty());
  fail_with_ =
      "a very long message from the lab about why this file could not be written, longer than any dialog is "
      "wide, so that it must wrap onto several lines to be read at all";
  type("x");
  enter();
  EXPECT_TRUE(dialog_open()) << "a failure leaves the dialog open, saying why";
  EXPECT_EQ(file_chooser_error(), fail_with_);
  EXPECT_EQ(take_file_chooser_report(), "");
  frame();  // the message drawn, its size counted
  const ImGuiWindow* dialog = nullptr;
  for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows)
    if ((w->Flags & ImGuiWindowFlags_Modal) && w->Active) dialog = w;
  ASSERT_NE(dialog, nullptr);
  EXPECT_LE(dialog->ContentSize.x, dialog->Size.x) << "the message runs past the dialog's right edge";
  EXPECT_LE(dialog->Size.x, ImGui::GetIO().DisplaySize.x);
}

TEST_F(ChooserDialog, EscClosesTheDialogAndOnlyThen) {
  frame([] { EXPECT_FALSE(close_open_popups()) << "nothing open: Esc is the lab's"; });
  open_dialog();
  frame([] { EXPECT_TRUE(close_open_popups()); });
  frame();
  EXPECT_FALSE(dialog_open());
  EXPECT_TRUE(saved_.empty());
}

}  // namespace
}  // namespace cglab
