# The ARM-side software on its own.
# The real-chip HAL (sw/hal/linux_mmio_bus) on mapped files against the platform, access by access.
orbvp_add_test(test_mmio_hal SOURCES test_mmio_hal.cpp LIBS orbvp_platform)
