# strider_rt: real-time building blocks of striderd (lock-free buffers, release signal,
# latency histograms, thread scheduling). No dependency on the controller or the bus.
add_library(strider_rt STATIC latency_histogram.cc histogram_window.cc release_signal.cc monotonic_clock.cc thread_scheduling.cc)
target_include_directories(strider_rt PUBLIC ${STRIDER_INCLUDE_ROOT})
target_link_libraries(strider_rt PUBLIC Threads::Threads PRIVATE strider_warnings)
