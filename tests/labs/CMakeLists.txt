# Shared lab UI pieces: the about pages' Markdown and the UI fonts (no GL context needed).
cglab_test(labs_ui_tests SOURCES markdown_and_fonts_test.cpp DEPS cglab::labs)
