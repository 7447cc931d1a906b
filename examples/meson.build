# Examples users can copy, built and run by the tests (suite 'unit').
# deform: a deforming mesh's frame loop (topology once, ccs_surface_update
# per frame, double buffering with two evaluating threads).
deform = executable('deform', 'deform.c',
  dependencies: [ccsmooth_dep, dependency('threads')])
test('example_deform', deform, suite: 'unit')
