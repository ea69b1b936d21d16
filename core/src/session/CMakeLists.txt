target_sources(ulel_core PRIVATE
  command_rules.cpp
  event_code.cpp
  latency_histogram.cpp
  periodic_clock.cpp
  realtime_thread.cpp
  recorder.cpp
  safety_supervisor.cpp
  session_commands.cpp
  session_cycle.cpp
  session_engine.cpp
  session_motion.cpp
  session_plan.cpp
  session_recording_fault.cpp
  session_spasm.cpp
  spasm_detector.cpp
  telemetry.cpp)
