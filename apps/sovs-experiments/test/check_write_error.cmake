# SPDX-License-Identifier: GPL-3.0-or-later
# Makes FULL, a file of the output folder DIR, a link to /dev/full (a full disk), then checks as check_refused.cmake
# that the program fails with a message naming that file.
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
file(CREATE_LINK /dev/full ${DIR}/${FULL} SYMBOLIC)
include(${CMAKE_CURRENT_LIST_DIR}/../../check_refused.cmake)
