# ulel::app -> all modules + Qt 6 (Core; Widgets and Charts for offscreen plots): the `ulel`
# command line. The Widgets GUI will live here too.
# This is the only place that wires backends, recorder and engine together.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Charts)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/access/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
                          ${CMAKE_CURRENT_SOURCE_DIR}/plots/*.cpp
                          ${CMAKE_CURRENT_SOURCE_DIR}/session/*.cpp
                          ${CMAKE_CURRENT_SOURCE_DIR}/text/*.cpp)
add_library(ulel_app STATIC ${app_sources})
add_library(ulel::app ALIAS ulel_app)
target_include_directories(ulel_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Core headers use names such as emit(): Qt code here spells Q_EMIT / Q_SIGNALS / Q_SLOTS.
target_compile_definitions(ulel_app PUBLIC QT_NO_KEYWORDS)
target_link_libraries(ulel_app PUBLIC ulel::core ulel::hardware Qt6::Core Qt6::Widgets Qt6::Charts
                               PRIVATE ulel::project_options)
target_link_libraries(ulel_app PUBLIC ulel::protocols ulel::database)

add_executable(ulel main.cpp)
target_link_libraries(ulel PRIVATE ulel::app ulel::project_options)

# Qt Linguist translations (every translations/ulel_*.ts: English, French), compiled by CMake into this
# folder's ulel_*.qm and embedded at :/i18n. The tests load those .qm files (ULEL_QM_DIR).
# `cmake --build <dir> --target update_translations` refreshes the .ts files from the sources.
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
file(GLOB ulel_ts_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/ulel_*.ts)
# lupdate reads main.cpp (the executable's source) and the front end's text tables in app/text.
file(GLOB ulel_text_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/text/*.cpp)
qt_add_translations(ulel TS_FILES ${ulel_ts_files} SOURCES main.cpp ${ulel_text_sources} LUPDATE_OPTIONS -no-obsolete)
set_target_properties(ulel PROPERTIES ULEL_QM_DIR ${CMAKE_CURRENT_BINARY_DIR})
