# SPDX-License-Identifier: GPL-3.0-or-later
# Fails when Doxygen wrote any warning.
file(READ ${LOG} warnings)
if(NOT warnings STREQUAL "")
  message(FATAL_ERROR "Doxygen warnings:\n${warnings}")
endif()
