# The modules of src/vprbench/, lowest layer first, and what each may include and link: the layering of
# docs/architecture.md. Each list is complete (not just the layer below), so a reader sees at a glance what a
# module may use. cmake/check_layering.cmake enforces it on every #include "vprbench/<module>/..." of every
# non-test source; tests (*_test.cc) may include anything, testing/ included.
set(VPRBENCH_MODULES core io catalogue dataset search metrics technique results report analysis pipeline cli testing)
set(VPRBENCH_ALLOWED_core "")
set(VPRBENCH_ALLOWED_io core)
set(VPRBENCH_ALLOWED_catalogue core io)
set(VPRBENCH_ALLOWED_dataset core io)
set(VPRBENCH_ALLOWED_search core dataset)
set(VPRBENCH_ALLOWED_metrics core dataset search)
set(VPRBENCH_ALLOWED_technique core io dataset search)
set(VPRBENCH_ALLOWED_results core io dataset search metrics)
set(VPRBENCH_ALLOWED_report core io dataset search metrics results)
set(VPRBENCH_ALLOWED_analysis core io dataset search metrics technique results report)
set(VPRBENCH_ALLOWED_pipeline core io dataset search metrics technique results report analysis)
set(VPRBENCH_ALLOWED_cli core io catalogue dataset search metrics technique results report analysis pipeline)
set(VPRBENCH_ALLOWED_testing core io catalogue dataset search metrics technique results report analysis pipeline)
