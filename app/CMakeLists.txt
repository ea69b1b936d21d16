# The app layer, in four targets whose links are the layering (README, Layout):
#   ulel_services  the domain services every front end calls: access, session, protocols, patients,
#                  report (data, text, CSV), text, and the storage services (accounts, audit, devices, storage).
#                  Qt Core and Gui only: no Widgets, no CLI, no GUI.
#   ulel_charts    the charts drawn with Qt Charts (a QGraphicsView, hence Qt Widgets): the report's PDF
#                  and trend charts (report/progress_pdf, report/trend_chart) and the experiments' PNG plots
#                  (plots/). Links ulel_services.
#   ulel_cli       the command line (cli/). Links ulel_services and ulel_charts, never ulel_gui: `ulel gui`
#                  reaches the station through the entry main.cpp registers (cli/gui_entry.hpp).
#   ulel_gui       the therapist's station (gui/). Links ulel_services and ulel_charts, never ulel_cli.
#   ulel           the executable (main.cpp): links all of them and dispatches the commands.
# tests/app/architecture_test.cpp checks the includes keep to these arrows.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Charts Concurrent)

# Each service folder explicitly (a new one is added here, and to the architecture test).
set(ulel_service_dirs access accounts audit devices patients protocols report session storage text)
set(services_sources)
set(services_headers)
foreach(dir IN LISTS ulel_service_dirs)
  file(GLOB_RECURSE dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  file(GLOB_RECURSE dir_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.hpp)
  list(APPEND services_sources ${dir_sources})
  list(APPEND services_headers ${dir_headers})
endforeach()
# The report's Qt Charts part goes to ulel_charts.
set(chart_sources ${CMAKE_CURRENT_SOURCE_DIR}/report/progress_pdf.cpp ${CMAKE_CURRENT_SOURCE_DIR}/report/trend_chart.cpp)
set(chart_headers ${CMAKE_CURRENT_SOURCE_DIR}/report/progress_pdf.hpp ${CMAKE_CURRENT_SOURCE_DIR}/report/trend_chart.hpp)
list(REMOVE_ITEM services_sources ${chart_sources})
list(REMOVE_ITEM services_headers ${chart_headers})
file(GLOB_RECURSE plots_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plots/*.cpp)
file(GLOB_RECURSE plots_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plots/*.hpp)
list(APPEND chart_sources ${plots_sources})
list(APPEND chart_headers ${plots_headers})
file(GLOB_RECURSE cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
file(GLOB_RECURSE cli_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.hpp)
file(GLOB_RECURSE gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
file(GLOB_RECURSE gui_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.hpp)

add_library(ulel_services STATIC ${services_sources} ${services_headers})
add_library(ulel::services ALIAS ulel_services)
# session/session_controller.hpp is a QObject (QtCore signals to the GUI): moc.
set_target_properties(ulel_services PROPERTIES AUTOMOC ON)
# Every app target includes from app/ ("session/…", "cli/…"); the architecture test holds who may include what.
target_include_directories(ulel_services PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Core headers use names such as emit(): Qt code here spells Q_EMIT / Q_SIGNALS / Q_SLOTS.
target_compile_definitions(ulel_services PUBLIC QT_NO_KEYWORDS)
target_link_libraries(ulel_services PUBLIC ulel::core ulel::hardware ulel::protocols ulel::database Qt6::Core Qt6::Gui
                                    PRIVATE ulel::project_options)

add_library(ulel_charts STATIC ${chart_sources} ${chart_headers})
add_library(ulel::charts ALIAS ulel_charts)
target_link_libraries(ulel_charts PUBLIC ulel::services Qt6::Charts Qt6::Widgets PRIVATE ulel::project_options)

add_library(ulel_cli STATIC ${cli_sources} ${cli_headers})
add_library(ulel::cli ALIAS ulel_cli)
target_link_libraries(ulel_cli PUBLIC ulel::services ulel::charts Qt6::Core PRIVATE ulel::project_options)

add_library(ulel_gui STATIC ${gui_sources} ${gui_headers})
add_library(ulel::gui ALIAS ulel_gui)
# The GUI's QObjects need moc.
set_target_properties(ulel_gui PROPERTIES AUTOMOC ON)
target_link_libraries(ulel_gui PUBLIC ulel::services ulel::charts Qt6::Widgets Qt6::Charts Qt6::Concurrent
                               PRIVATE ulel::project_options)
# The shipped example protocols embedded at :/protocols/examples (gui/shell/protocol_examples.qrc):
# the protocols screen's templates and the demo clinic read them there (Q_INIT_RESOURCE in demo_clinic.cpp).
qt_add_resources(protocol_example_rcc ${CMAKE_CURRENT_SOURCE_DIR}/gui/shell/protocol_examples.qrc)
target_sources(ulel_gui PRIVATE ${protocol_example_rcc})

add_executable(ulel main.cpp)
target_link_libraries(ulel PRIVATE ulel::cli ulel::gui ulel::services Qt6::Widgets ulel::project_options)

# Qt Linguist translations (every translations/ulel_*.ts: English, French), compiled by CMake into this
# folder's ulel_*.qm and embedded at :/i18n. The tests load those .qm files (ULEL_QM_DIR).
# `cmake --build <dir> --target update_translations` refreshes the .ts files from the sources.
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
file(GLOB ulel_ts_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/ulel_*.ts)
# lupdate scans every app source: main.cpp, the services, the charts, the CLI and the GUI.
qt_add_translations(ulel TS_FILES ${ulel_ts_files}
                    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${services_sources} ${services_headers} ${chart_sources}
                            ${chart_headers} ${cli_sources} ${cli_headers} ${gui_sources} ${gui_headers}
                    LUPDATE_OPTIONS -no-obsolete)
set_target_properties(ulel PROPERTIES ULEL_QM_DIR ${CMAKE_CURRENT_BINARY_DIR})
