# Software that runs on the ARM cores: the accelerator's register-level driver and the SLAM
# front end. No SystemC here: the platform backs sw::BusIo with TLM transactions, the real chip
# with the Linux MMIO backend of hal/ (mmap'ed windows, UIO interrupts).
add_library(orbvp_sw STATIC software_config.cpp orb_driver.cpp camera_driver.cpp slam_frontend.cpp frame_task.cpp software_orb.cpp
  hal/mapped_window.cpp hal/uio_interrupt.cpp hal/linux_mmio_bus.cpp hal/recording_bus_io.cpp)
target_link_libraries(orbvp_sw PUBLIC orbvp_model)
