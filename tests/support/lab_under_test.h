// Test helper: one lab's model and the view that draws it, made as the registry makes them (the
// model from the context, the view of that model) and set up in the GL context current now, torn
// down with it — what LabHost (app/lab_host.h) holds, for a test of one lab that links only that
// lab's view target (cglab::LAB_view) and calls its halves directly.
#pragma once

#include "labs/lab_context.h"

namespace cglab::testing {

template <typename Model, typename View> struct LabUnderTest {
  explicit LabUnderTest(const LabContext& context) : model(context), view(model) { view.setup(); }
  ~LabUnderTest() { view.teardown(); }
  LabUnderTest(const LabUnderTest&) = delete;
  LabUnderTest& operator=(const LabUnderTest&) = delete;

  Model model;
  View view;  // after model: made from it, destroyed before it
};

}  // namespace cglab::testing
