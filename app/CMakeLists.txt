# ulel::app -> all modules + Qt 6 (Widgets, Charts, Concurrent): the `ulel` command line and the
# therapist's station (gui/: a Qt Widgets GUI over the same services).
# This is the only place that wires backends, recorder and engine together.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Charts Concurrent)
file(GLOB_RECURSE app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/access/*.cpp
                  ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/patients/*.cpp
                  ${CMAKE_CURRENT_SOURCE_DIR}/plots/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/protocols/*.cpp
                  ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp
                  ${CMAKE_CURRENT_SOURCE_DIR}/session/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/text/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/accounts/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/audit/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/devices/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/storage/*.cpp)
file(GLOB_RECURSE app_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(ulel_app STATIC ${app_sources} ${app_headers})
# The GUI's QObjects (gui/) need moc.
set_target_properties(ulel_app PROPERTIES AUTOMOC ON)
add_library(ulel::app ALIAS ulel_app)
# The shipped example protocols embedded at :/protocols/examples (gui/shell/protocol_examples.qrc):
# the protocols screen's templates and the demo clinic read them there (Q_INIT_RESOURCE in demo_clinic.cpp).
qt_add_resources(protocol_example_rcc ${CMAKE_CURRENT_SOURCE_DIR}/gui/shell/protocol_examples.qrc)
target_sources(ulel_app PRIVATE ${protocol_example_rcc})
target_include_directories(ulel_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Core headers use names such as emit(): Qt code here spells Q_EMIT / Q_SIGNALS / Q_SLOTS.
target_compile_definitions(ulel_app PUBLIC QT_NO_KEYWORDS)
target_link_libraries(ulel_app PUBLIC ulel::core ulel::hardware Qt6::Core Qt6::Widgets Qt6::Charts Qt6::Concurrent
                               PRIVATE ulel::project_options)
target_link_libraries(ulel_app PUBLIC ulel::protocols ulel::database)

add_executable(ulel main.cpp)
target_link_libraries(ulel PRIVATE ulel::app ulel::project_options)

# Qt Linguist translations (every translations/ulel_*.ts: English, French), compiled by CMake into this
# folder's ulel_*.qm and embedded at :/i18n. The tests load those .qm files (ULEL_QM_DIR).
# `cmake --build <dir> --target update_translations` refreshes the .ts files from the sources.
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
file(GLOB ulel_ts_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/ulel_*.ts)
# lupdate scans every app source: main.cpp, the CLI, the GUI, the report and the texts of events and errors.
qt_add_translations(ulel TS_FILES ${ulel_ts_files} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${app_sources} ${app_headers}
                    LUPDATE_OPTIONS -no-obsolete)
set_target_properties(ulel PROPERTIES ULEL_QM_DIR ${CMAKE_CURRENT_BINARY_DIR})
