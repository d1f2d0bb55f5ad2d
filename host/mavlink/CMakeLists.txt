# MAVLink output of `vlp live --mavlink URL` (docs/mavlink.md): each located
# window as ODOMETRY or VISION_POSITION_ESTIMATE, HEARTBEAT at 1 Hz, TIMESYNC
# answered, over UDP or a serial port.
#
# The MAVLink C headers are generated at build time, into the build tree, by
# the generator and the message definitions (common.xml) of the pymavlink the
# project environment pins (tools/python-requirements.txt): Debian has no
# MAVLink package, and nothing generated is committed.
set(VLP_VENV_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python)
if(NOT EXISTS ${VLP_VENV_PYTHON})
  message(FATAL_ERROR "host/mavlink: ${VLP_VENV_PYTHON} not found: run tools/install-deps (it creates .venv "
                      "with pymavlink, whose generator makes the MAVLink headers)")
endif()
execute_process(
  COMMAND ${VLP_VENV_PYTHON} -c "import os, pymavlink; print(os.path.dirname(pymavlink.__file__))"
  OUTPUT_VARIABLE pymavlink_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE pymavlink_missing ERROR_QUIET)
set(mavlink_xml_dir ${pymavlink_dir}/dialects/v20)
if(pymavlink_missing OR NOT EXISTS ${mavlink_xml_dir}/common.xml)
  message(FATAL_ERROR "host/mavlink: pymavlink (with dialects/v20/common.xml) is not installed in .venv: "
                      "run tools/install-deps")
endif()

set(mavlink_out ${CMAKE_CURRENT_BINARY_DIR}/generated/mavlink)
set(mavlink_headers ${mavlink_out}/protocol.h ${mavlink_out}/common/mavlink.h ${mavlink_out}/common/common.h
    ${mavlink_out}/common/mavlink_msg_odometry.h ${mavlink_out}/common/mavlink_msg_vision_position_estimate.h
    ${mavlink_out}/common/mavlink_msg_timesync.h ${mavlink_out}/minimal/mavlink_msg_heartbeat.h)
add_custom_command(
  OUTPUT ${mavlink_headers}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${mavlink_out}
  COMMAND ${VLP_VENV_PYTHON} -m pymavlink.tools.mavgen --lang=C --wire-protocol=2.0 --output=${mavlink_out}
          ${mavlink_xml_dir}/common.xml
  DEPENDS ${mavlink_xml_dir}/common.xml ${mavlink_xml_dir}/standard.xml ${mavlink_xml_dir}/minimal.xml
          ${pymavlink_dir}/generator/mavgen_c.py
  COMMENT "MAVLink C headers: pymavlink's mavgen, common.xml, wire protocol 2.0"
  VERBATIM)
add_custom_target(vlp_mavlink_headers DEPENDS ${mavlink_headers})

# The generated headers, for the code that packs and parses messages (and its
# tests). Byte-wise field access: the payload's int64/float fields are read
# through unaligned pointers otherwise (UBSan).
add_library(vlp_mavlink_c INTERFACE)
target_include_directories(vlp_mavlink_c SYSTEM INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(vlp_mavlink_c INTERFACE MAVLINK_ALIGNED_FIELDS=0)
add_dependencies(vlp_mavlink_c vlp_mavlink_headers)

find_package(Threads REQUIRED)
add_library(vlp_mavlink STATIC link_url.cpp link.cpp pose_message.cpp sent_fields.cpp mavlink_sink.cpp
  mavlink_options.cpp)
target_include_directories(vlp_mavlink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_mavlink PUBLIC vlp_live vlp_frames vlp_common Eigen3::Eigen Threads::Threads PRIVATE vlp_mavlink_c)
add_dependencies(vlp_mavlink vlp_mavlink_headers)

# `vlp live --mavlink ...` (host/live/command.cpp).
if(TARGET vlp_live_command)
  target_link_libraries(vlp_live_command PUBLIC vlp_mavlink)
  target_compile_definitions(vlp_live_command PRIVATE VLP_HAVE_MAVLINK=1)
endif()
