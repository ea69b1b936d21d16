target_sources(ulel_core PRIVATE
  command_rules.cpp
  latency_histogram.cpp
  recorder.cpp
  safety_supervisor.cpp
  session_cycle.cpp
  session_engine.cpp
  session_plan.cpp
  session_recording_fault.cpp
  session_spasm.cpp
  spasm_detector.cpp
  telemetry.cpp)
