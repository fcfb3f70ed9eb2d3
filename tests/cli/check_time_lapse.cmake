# sky_scene --time-lapse DIR --frames 3 writes exactly frame_00000.png .. frame_00002.png.
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${SKY} --headless --width 48 --height 32 --frames 3 --frame-seconds 0.2 --time-lapse ${DIR}
                        --out ${DIR}.png RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "sky_scene --time-lapse exited with ${code}")
endif()
file(GLOB frames ${DIR}/*.png)
list(LENGTH frames count)
if(NOT count EQUAL 3 OR NOT EXISTS ${DIR}/frame_00002.png)
  message(FATAL_ERROR "expected 3 frames in ${DIR}, found ${count}: ${frames}")
endif()
