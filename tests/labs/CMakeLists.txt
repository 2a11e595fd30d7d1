# Shared lab UI pieces: the about pages' Markdown and the UI fonts (no GL context needed).
cglab_test(labs_ui_tests SOURCES markdown_and_fonts_test.cpp DEPS cglab::labs)
# The panel's file chooser: its rules, and the dialog driven through Dear ImGui without a window.
cglab_test(labs_file_chooser_tests SOURCES file_chooser_test.cpp DEPS cglab::labs)
