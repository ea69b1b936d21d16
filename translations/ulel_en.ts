<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>AccessControl</name>
    <message>
        <location filename="../app/access/access_control.cpp" line="73"/>
        <source>permission denied: %1</source>
        <translation>permission denied: %1</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="80"/>
        <source>this database has accounts: log in to %1</source>
        <translation>this database has accounts: log in to %1</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="86"/>
        <source>the account is disabled</source>
        <translation>the account is disabled</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="89"/>
        <source>the role %1 may not %2</source>
        <translation>the role %1 may not %2</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="105"/>
        <source>this device file is not approved for sessions (new, or changed since an administrator approved it): an administrator saves the station&apos;s robot in the Settings again</source>
        <translation>this device file is not approved for sessions (new, or changed since an administrator approved it): an administrator saves the station&apos;s robot in the Settings again</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="121"/>
        <source>the first account must be an admin (ulel therapist add --username NAME --role admin)</source>
        <translation>the first account must be an admin (ulel therapist add --username NAME --role admin)</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="130"/>
        <source>accounts exist: only an admin may create accounts</source>
        <translation>accounts exist: only an admin may create accounts</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="149"/>
        <source>an admin cannot disable their own account</source>
        <translation>an admin cannot disable their own account</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="175"/>
        <source>accounts exist: log in to act as &apos;%1&apos;</source>
        <translation>accounts exist: log in to act as &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="181"/>
        <source>&apos;%1&apos; is a login account</source>
        <translation>&apos;%1&apos; is a login account</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="51"/>
        <source>--password-stdin: no password on standard input</source>
        <translation>--password-stdin: no password on standard input</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="57"/>
        <source>no password: run in a terminal, or give --password-stdin or ULEL_PASSWORD</source>
        <translation>no password: run in a terminal, or give --password-stdin or ULEL_PASSWORD</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="66"/>
        <source>this database has no accounts yet: create the first admin with &apos;ulel therapist add --username NAME --role admin&apos;</source>
        <translation>this database has no accounts yet: create the first admin with &apos;ulel therapist add --username NAME --role admin&apos;</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="71"/>
        <source>this database has accounts: --user NAME is required</source>
        <translation>this database has accounts: --user NAME is required</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="114"/>
        <source>--password-stdin: no new password on standard input</source>
        <translation>--password-stdin: no new password on standard input</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="120"/>
        <source>no new password: run in a terminal, or give --password-stdin or ULEL_NEW_PASSWORD</source>
        <translation>no new password: run in a terminal, or give --password-stdin or ULEL_NEW_PASSWORD</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="124"/>
        <source>the two passwords differ; nothing was changed</source>
        <translation>the two passwords differ; nothing was changed</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.hpp" line="87"/>
        <source>login failed: wrong user name or password, or the account is disabled or locked</source>
        <translation>login failed: wrong user name or password, or the account is disabled or locked</translation>
    </message>
</context>
<context>
    <name>ExportFile</name>
    <message>
        <location filename="../app/report/export_file.cpp" line="12"/>
        <source>&apos;%1&apos; does not name a file</source>
        <translation>&apos;%1&apos; does not name a file</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="16"/>
        <source>&apos;%1&apos; is a symbolic link, not a regular file; not replaced</source>
        <translation>&apos;%1&apos; is a symbolic link, not a regular file; not replaced</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="20"/>
        <source>&apos;%1&apos; is a directory, not a regular file; not replaced</source>
        <translation>&apos;%1&apos; is a directory, not a regular file; not replaced</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="23"/>
        <source>&apos;%1&apos; is not a regular file; not replaced</source>
        <translation>&apos;%1&apos; is not a regular file; not replaced</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="25"/>
        <source>&apos;%1&apos; is read-only; not replaced</source>
        <translation>&apos;%1&apos; is read-only; not replaced</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="29"/>
        <source>cannot write &apos;%1&apos;: no folder &apos;%2&apos;</source>
        <translation>cannot write &apos;%1&apos;: no folder &apos;%2&apos;</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="32"/>
        <source>cannot write &apos;%1&apos;: the folder is not writable</source>
        <translation>cannot write &apos;%1&apos;: the folder is not writable</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="40"/>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>cannot write &apos;%1&apos;: %2</translation>
    </message>
</context>
<context>
    <name>ProgressPdf</name>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="35"/>
        <source>female</source>
        <translation>female</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="37"/>
        <source>male</source>
        <translation>male</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="39"/>
        <source>other</source>
        <translation>other</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="49"/>
        <source>left</source>
        <translation>left</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="51"/>
        <source>right</source>
        <translation>right</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="53"/>
        <source>both</source>
        <translation>both</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="63"/>
        <source>low</source>
        <translation>low</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="65"/>
        <source>medium</source>
        <translation>medium</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="67"/>
        <source>high</source>
        <translation>high</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="76"/>
        <source>ULEL therapy station</source>
        <translation>ULEL therapy station</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="146"/>
        <source>Progress report</source>
        <translation>Progress report</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="148"/>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="150"/>
        <source>Database: %1 · generated %2 by %3</source>
        <translation>Database: %1 · generated %2 by %3</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="155"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="157"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="158"/>
        <source>Identifier</source>
        <translation>Identifier</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="164"/>
        <source>Birth date</source>
        <translation>Birth date</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="165"/>
        <source>Sex</source>
        <translation>Sex</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="166"/>
        <source>Affected side</source>
        <translation>Affected side</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="167"/>
        <source>Height / mass</source>
        <translation>Height / mass</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="172"/>
        <source>%1 %2° to %3°</source>
        <translation>%1 %2° to %3°</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="174"/>
        <source>%1 not prescribed</source>
        <translation>%1 not prescribed</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="176"/>
        <source>Prescribed range</source>
        <translation>Prescribed range</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="178"/>
        <source>Spasm sensitivity</source>
        <translation>Spasm sensitivity</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="180"/>
        <source>Archived</source>
        <translation>Archived</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="187"/>
        <source>Sessions (%1)</source>
        <translation>Sessions (%1)</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="189"/>
        <source>No session yet.</source>
        <translation>No session yet.</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="194"/>
        <location filename="../app/report/progress_pdf.cpp" line="266"/>
        <source>Joint</source>
        <translation>Joint</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="203"/>
        <source>therapist: %1</source>
        <translation>therapist: %1</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="207"/>
        <source>duration %1</source>
        <translation>duration %1</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="220"/>
        <source>Note by %1, %2:</source>
        <translation>Note by %1, %2:</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="229"/>
        <source>RTE: relative tracking error; MCV: maximal control value |u|; τh: estimated interaction torque; k, b: identified passive stiffness and viscosity. “—”: not computed or withheld.</source>
        <translation>RTE: relative tracking error; MCV: maximal control value |u|; τh: estimated interaction torque; k, b: identified passive stiffness and viscosity. “—”: not computed or withheld.</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="305"/>
        <source>Therapist&apos;s notes (patient record)</source>
        <translation>Therapist&apos;s notes (patient record)</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="243"/>
        <source>%1: k and b withheld (%2)</source>
        <translation>%1: k and b withheld (%2)</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="250"/>
        <source>t = %1 s: %2</source>
        <translation>t = %1 s: %2</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="260"/>
        <source>Safety events and withheld fits</source>
        <translation>Safety events and withheld fits</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="264"/>
        <source>Trend across sessions</source>
        <translation>Trend across sessions</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="274"/>
        <source>first → last (slope per session)</source>
        <translation>first → last (slope per session)</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="292"/>
        <source>Trend charts</source>
        <translation>Trend charts</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="326"/>
        <source>Progress report — %1</source>
        <translation>Progress report — %1</translation>
    </message>
</context>
<context>
    <name>QCommandLineParser</name>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="17"/>
        <source>Usage: %1</source>
        <translation>Usage: %1</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="18"/>
        <source>[options]</source>
        <translation>[options]</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="19"/>
        <source>Options:</source>
        <translation>Options:</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="20"/>
        <source>Arguments:</source>
        <translation>Arguments:</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="21"/>
        <source>Displays help on commandline options.</source>
        <translation>Displays help on commandline options.</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="22"/>
        <source>Displays help including Qt specific options.</source>
        <translation>Displays help including Qt specific options.</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="23"/>
        <source>Displays version information.</source>
        <translation>Displays version information.</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="24"/>
        <source>Unknown option &apos;%1&apos;.</source>
        <translation>Unknown option &apos;%1&apos;.</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="25"/>
        <source>Unknown options: %1.</source>
        <translation>Unknown options: %1.</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="26"/>
        <source>Missing value after &apos;%1&apos;.</source>
        <translation>Missing value after &apos;%1&apos;.</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="27"/>
        <source>Unexpected value after &apos;%1&apos;.</source>
        <translation>Unexpected value after &apos;%1&apos;.</translation>
    </message>
</context>
<context>
    <name>ReportPdf</name>
    <message>
        <location filename="../app/cli/report_pdf.cpp" line="23"/>
        <source>setup mode</source>
        <translation>setup mode</translation>
    </message>
    <message>
        <location filename="../app/cli/report_pdf.cpp" line="32"/>
        <source>wrote the progress report of %1 (%2 session(s)) to %3</source>
        <translation>wrote the progress report of %1 (%2 session(s)) to %3</translation>
    </message>
</context>
<context>
    <name>ReportText</name>
    <message>
        <location filename="../app/report/report_text.cpp" line="29"/>
        <source>Relative tracking error (RTE)</source>
        <translation>Relative tracking error (RTE)</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="31"/>
        <source>Maximal control value (MCV)</source>
        <translation>Maximal control value (MCV)</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="33"/>
        <source>Interaction torque τh, RMS</source>
        <translation>Interaction torque τh, RMS</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="35"/>
        <source>Interaction torque τh, peak</source>
        <translation>Interaction torque τh, peak</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="37"/>
        <source>Passive stiffness k</source>
        <translation>Passive stiffness k</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="39"/>
        <source>Passive viscosity b</source>
        <translation>Passive viscosity b</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="47"/>
        <source>RTE</source>
        <translation>RTE</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="49"/>
        <source>MCV</source>
        <translation>MCV</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="51"/>
        <source>τh RMS</source>
        <translation>τh RMS</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="53"/>
        <source>τh peak</source>
        <translation>τh peak</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="55"/>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="57"/>
        <source>b</source>
        <translation>b</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="115"/>
        <source>running</source>
        <translation>running</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="117"/>
        <source>completed</source>
        <translation>completed</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="119"/>
        <source>stopped</source>
        <translation>stopped</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="121"/>
        <source>faulted</source>
        <translation>faulted</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="123"/>
        <source>interrupted</source>
        <translation>interrupted</translation>
    </message>
    <message>
        <location filename="../app/report/trend_chart.cpp" line="195"/>
        <source>%1 (%2): no value yet</source>
        <translation>%1 (%2): no value yet</translation>
    </message>
</context>
<context>
    <name>ShellText</name>
    <message>
        <location filename="../app/gui/shell/shell_text.cpp" line="11"/>
        <source>login failed: wrong user name or password, or the account is disabled or locked</source>
        <translation>login failed: wrong user name or password, or the account is disabled or locked</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/shell_text.cpp" line="14"/>
        <source>the two passwords differ; nothing was changed</source>
        <translation>the two passwords differ; nothing was changed</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/shell_text.cpp" line="27"/>
        <source>unexpected error</source>
        <translation>unexpected error</translation>
    </message>
</context>
<context>
    <name>StationTour</name>
    <message>
        <location filename="../app/gui/shell/station_tour.cpp" line="55"/>
        <source>cannot write &apos;%1&apos;</source>
        <translation>cannot write &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/station_tour.cpp" line="79"/>
        <source>cannot create &apos;%1&apos;</source>
        <translation>cannot create &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/station_tour.cpp" line="83"/>
        <source>no temporary directory for the tour&apos;s database</source>
        <translation>no temporary directory for the tour&apos;s database</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/station_tour.cpp" line="128"/>
        <source>the tour could not log in through the log-in screen</source>
        <translation>the tour could not log in through the log-in screen</translation>
    </message>
</context>
<context>
    <name>error</name>
    <message>
        <location filename="../app/text/error_text.cpp" line="24"/>
        <source>protocol.refused</source>
        <translation>protocol.refused</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="25"/>
        <source>protocol.range.below_device_limit</source>
        <translation>protocol.range.below_device_limit</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="26"/>
        <source>protocol.range.above_device_limit</source>
        <translation>protocol.range.above_device_limit</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="27"/>
        <source>protocol.range.below_patient_minimum</source>
        <translation>protocol.range.below_patient_minimum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="28"/>
        <source>protocol.range.above_patient_maximum</source>
        <translation>protocol.range.above_patient_maximum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="29"/>
        <source>protocol.range.none_admissible</source>
        <translation>protocol.range.none_admissible</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="30"/>
        <source>protocol.patient_range.invalid</source>
        <translation>protocol.patient_range.invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="31"/>
        <source>protocol.limits.margin_invalid</source>
        <translation>protocol.limits.margin_invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="32"/>
        <source>protocol.limits.speed_cap_invalid</source>
        <translation>protocol.limits.speed_cap_invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="33"/>
        <source>protocol.speed.above_clinical_cap</source>
        <translation>protocol.speed.above_clinical_cap</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="34"/>
        <source>protocol.speed.above_device_nominal</source>
        <translation>protocol.speed.above_device_nominal</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="35"/>
        <source>protocol.motion.not_finite</source>
        <translation>protocol.motion.not_finite</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="36"/>
        <source>protocol.motion.zero_amplitude</source>
        <translation>protocol.motion.zero_amplitude</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="37"/>
        <source>protocol.motion.max_below_min</source>
        <translation>protocol.motion.max_below_min</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="38"/>
        <source>protocol.pace.exactly_one</source>
        <translation>protocol.pace.exactly_one</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="39"/>
        <source>protocol.pace.period_invalid</source>
        <translation>protocol.pace.period_invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="40"/>
        <source>protocol.pace.peak_speed_invalid</source>
        <translation>protocol.pace.peak_speed_invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="41"/>
        <source>protocol.pace.period_too_long</source>
        <translation>protocol.pace.period_too_long</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="42"/>
        <source>protocol.pace.peak_speed_too_slow</source>
        <translation>protocol.pace.peak_speed_too_slow</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="43"/>
        <source>protocol.ramp.min_duration_invalid</source>
        <translation>protocol.ramp.min_duration_invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="44"/>
        <source>protocol.ramp.min_duration_too_long</source>
        <translation>protocol.ramp.min_duration_too_long</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="45"/>
        <source>protocol.ramp.accel_invalid</source>
        <translation>protocol.ramp.accel_invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="46"/>
        <source>protocol.ramp.accel_too_low</source>
        <translation>protocol.ramp.accel_too_low</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="47"/>
        <source>protocol.ramp.speed_invalid</source>
        <translation>protocol.ramp.speed_invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="48"/>
        <source>protocol.ramp.speed_too_low</source>
        <translation>protocol.ramp.speed_too_low</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="49"/>
        <source>protocol.session.too_long</source>
        <translation>protocol.session.too_long</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="50"/>
        <source>protocol.order.unknown_joint</source>
        <translation>protocol.order.unknown_joint</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="51"/>
        <source>protocol.order.not_moving</source>
        <translation>protocol.order.not_moving</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="52"/>
        <source>protocol.order.twice</source>
        <translation>protocol.order.twice</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="53"/>
        <source>protocol.order.missing</source>
        <translation>protocol.order.missing</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="54"/>
        <source>protocol.progressive.fraction_invalid</source>
        <translation>protocol.progressive.fraction_invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="55"/>
        <source>protocol.progressive.cycles_out_of_range</source>
        <translation>protocol.progressive.cycles_out_of_range</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="56"/>
        <source>protocol.rest_pose.not_finite</source>
        <translation>protocol.rest_pose.not_finite</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="57"/>
        <source>protocol.id.empty</source>
        <translation>protocol.id.empty</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="58"/>
        <source>protocol.controller.unknown</source>
        <translation>protocol.controller.unknown</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="59"/>
        <source>protocol.observer.unknown</source>
        <translation>protocol.observer.unknown</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="60"/>
        <source>protocol.repetitions.out_of_range</source>
        <translation>protocol.repetitions.out_of_range</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="61"/>
        <source>protocol.sets.out_of_range</source>
        <translation>protocol.sets.out_of_range</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="62"/>
        <source>protocol.rest.invalid</source>
        <translation>protocol.rest.invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="63"/>
        <source>protocol.rest.too_long</source>
        <translation>protocol.rest.too_long</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="64"/>
        <source>protocol.joints.none_moves</source>
        <translation>protocol.joints.none_moves</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="65"/>
        <source>protocol.start_pose.not_finite</source>
        <translation>protocol.start_pose.not_finite</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="66"/>
        <source>protocol.start_pose.outside_device_range</source>
        <translation>protocol.start_pose.outside_device_range</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="68"/>
        <source>protocol.file.malformed_json</source>
        <translation>protocol.file.malformed_json</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="69"/>
        <source>protocol.file.not_an_object</source>
        <translation>protocol.file.not_an_object</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="70"/>
        <source>protocol.file.field_missing</source>
        <translation>protocol.file.field_missing</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="71"/>
        <source>protocol.file.field_type</source>
        <translation>protocol.file.field_type</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="72"/>
        <source>protocol.file.field_out_of_range</source>
        <translation>protocol.file.field_out_of_range</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="73"/>
        <source>protocol.file.unknown_field</source>
        <translation>protocol.file.unknown_field</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="74"/>
        <source>protocol.file.field_conflict</source>
        <translation>protocol.file.field_conflict</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="75"/>
        <source>protocol.file.range_exclusive</source>
        <translation>protocol.file.range_exclusive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="76"/>
        <source>protocol.file.one_pace</source>
        <translation>protocol.file.one_pace</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="77"/>
        <source>protocol.file.pose_size</source>
        <translation>protocol.file.pose_size</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="78"/>
        <source>protocol.file.format</source>
        <translation>protocol.file.format</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="79"/>
        <source>protocol.file.version</source>
        <translation>protocol.file.version</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="80"/>
        <source>protocol.file.mode</source>
        <translation>protocol.file.mode</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="81"/>
        <source>protocol.file.order_joint</source>
        <translation>protocol.file.order_joint</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="82"/>
        <source>protocol.file.cannot_open</source>
        <translation>protocol.file.cannot_open</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="83"/>
        <source>protocol.file.cannot_read</source>
        <translation>protocol.file.cannot_read</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="84"/>
        <source>protocol.file.cannot_write</source>
        <translation>protocol.file.cannot_write</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="85"/>
        <source>protocol.file.not_regular</source>
        <translation>protocol.file.not_regular</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="86"/>
        <source>protocol.file.too_large</source>
        <translation>protocol.file.too_large</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="87"/>
        <source>protocol.file.read_only</source>
        <translation>protocol.file.read_only</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="88"/>
        <source>protocol.file.not_a_file_name</source>
        <translation>protocol.file.not_a_file_name</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="90"/>
        <source>device_config.malformed_json</source>
        <translation>device_config.malformed_json</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="91"/>
        <source>device_config.not_an_object</source>
        <translation>device_config.not_an_object</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="92"/>
        <source>device_config.unknown_field</source>
        <translation>device_config.unknown_field</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="93"/>
        <source>device_config.field_type</source>
        <translation>device_config.field_type</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="94"/>
        <source>device_config.format</source>
        <translation>device_config.format</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="95"/>
        <source>device_config.version</source>
        <translation>device_config.version</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="96"/>
        <source>device_config.invalid</source>
        <translation>device_config.invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="97"/>
        <source>device_config.cannot_read</source>
        <translation>device_config.cannot_read</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="98"/>
        <source>device_config.cannot_write</source>
        <translation>device_config.cannot_write</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="100"/>
        <source>database.not_found.patient</source>
        <translation>database.not_found.patient</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="101"/>
        <source>database.not_found.patient_identifier</source>
        <translation>database.not_found.patient_identifier</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="102"/>
        <source>database.not_found.protocol</source>
        <translation>database.not_found.protocol</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="103"/>
        <source>database.not_found.session</source>
        <translation>database.not_found.session</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="104"/>
        <source>database.not_found.therapist</source>
        <translation>database.not_found.therapist</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="105"/>
        <source>database.not_found.username</source>
        <translation>database.not_found.username</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="106"/>
        <source>database.schema.newer</source>
        <translation>database.schema.newer</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="107"/>
        <source>database.schema.negative</source>
        <translation>database.schema.negative</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="108"/>
        <source>database.foreign.application_id</source>
        <translation>database.foreign.application_id</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="109"/>
        <source>database.foreign.tables</source>
        <translation>database.foreign.tables</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="110"/>
        <source>database.migration.failed</source>
        <translation>database.migration.failed</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="111"/>
        <source>database.failure</source>
        <translation>database.failure</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="112"/>
        <source>database.sqlite</source>
        <translation>database.sqlite</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="114"/>
        <source>clinic.name.invalid</source>
        <translation>clinic.name.invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="115"/>
        <source>clinic.contact.invalid</source>
        <translation>clinic.contact.invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="116"/>
        <source>device_config.document.invalid</source>
        <translation>device_config.document.invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="117"/>
        <source>session.note.invalid</source>
        <translation>session.note.invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="118"/>
        <source>session.note.running</source>
        <translation>session.note.running</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="120"/>
        <source>patient.identifier.invalid</source>
        <translation>patient.identifier.invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="121"/>
        <source>patient.identifier.duplicate</source>
        <translation>patient.identifier.duplicate</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="122"/>
        <source>patient.name.empty</source>
        <translation>patient.name.empty</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="123"/>
        <source>patient.name.not_utf8</source>
        <translation>patient.name.not_utf8</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="124"/>
        <source>patient.birth_date.invalid</source>
        <translation>patient.birth_date.invalid</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="125"/>
        <source>patient.birth_date.future</source>
        <translation>patient.birth_date.future</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="126"/>
        <source>patient.height.out_of_range</source>
        <translation>patient.height.out_of_range</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="127"/>
        <source>patient.mass.out_of_range</source>
        <translation>patient.mass.out_of_range</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="128"/>
        <source>patient.range.out_of_bounds</source>
        <translation>patient.range.out_of_bounds</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="129"/>
        <source>patient.range.min_not_below_max</source>
        <translation>patient.range.min_not_below_max</translation>
    </message>
</context>
<context>
    <name>error-word</name>
    <message>
        <location filename="../app/text/error_text.cpp" line="139"/>
        <source>minimum</source>
        <translation>minimum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="140"/>
        <source>maximum</source>
        <translation>maximum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="141"/>
        <source>rest pose</source>
        <translation>rest pose</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="142"/>
        <source>peak speed</source>
        <translation>peak speed</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="143"/>
        <source>ramp-in speed limit</source>
        <translation>ramp-in speed limit</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="144"/>
        <source>ramp-out speed limit</source>
        <translation>ramp-out speed limit</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="145"/>
        <source>ramp-in</source>
        <translation>ramp-in</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="146"/>
        <source>ramp-out</source>
        <translation>ramp-out</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="147"/>
        <source>a number</source>
        <translation>a number</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="148"/>
        <source>numbers</source>
        <translation>numbers</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="149"/>
        <source>an integer</source>
        <translation>an integer</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="150"/>
        <source>a string</source>
        <translation>a string</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="151"/>
        <source>an object</source>
        <translation>an object</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="152"/>
        <source>an array</source>
        <translation>an array</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="153"/>
        <source>true or false</source>
        <translation>true or false</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="155"/>
        <source>an array of exactly 3 objects (shoulder, elbow, wrist)</source>
        <translation>an array of exactly 3 objects (shoulder, elbow, wrist)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="156"/>
        <source>a string naming an observer</source>
        <translation>a string naming an observer</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="158"/>
        <source>is empty</source>
        <translation>is empty</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="159"/>
        <source>is not valid UTF-8 text</source>
        <translation>is not valid UTF-8 text</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="160"/>
        <source>is too long</source>
        <translation>is too long</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="162"/>
        <source>contains a control character (a line break, a tab, ...)</source>
        <translation>contains a control character (a line break, a tab, ...)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="163"/>
        <source>begins or ends with white space</source>
        <translation>begins or ends with white space</translation>
    </message>
</context>
<context>
    <name>joint</name>
    <message>
        <location filename="../app/text/joint_text.cpp" line="13"/>
        <source>shoulder</source>
        <translation>shoulder</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="13"/>
        <source>elbow</source>
        <translation>elbow</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="13"/>
        <source>wrist</source>
        <translation>wrist</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="19"/>
        <source>unknown joint</source>
        <translation>unknown joint</translation>
    </message>
</context>
<context>
    <name>ulel</name>
    <message>
        <location filename="../app/main.cpp" line="35"/>
        <source>The therapist&apos;s station (Qt Widgets window).</source>
        <translation>The therapist&apos;s station (Qt Widgets window).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="37"/>
        <source>Evaluate the dynamic model (tau, M, C, G) at one state, as JSON.</source>
        <translation>Evaluate the dynamic model (tau, M, C, G) at one state, as JSON.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="40"/>
        <source>Run the simulated plant closed-loop in lockstep and print tracking figures.</source>
        <translation>Run the simulated plant closed-loop in lockstep and print tracking figures.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="44"/>
        <source>Reproduce the thesis&apos;s experiments in simulation, beside the thesis&apos;s numbers.</source>
        <translation>Reproduce the thesis&apos;s experiments in simulation, beside the thesis&apos;s numbers.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="48"/>
        <source>Identify the dynamic parameters on the simulated plant (online or least squares).</source>
        <translation>Identify the dynamic parameters on the simulated plant (online or least squares).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="50"/>
        <source>Add, edit, archive, restore, list and show patients.</source>
        <translation>Add, edit, archive, restore, list and show patients.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="52"/>
        <source>Prescribe, import, export, list and show exercise protocols.</source>
        <translation>Prescribe, import, export, list and show exercise protocols.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="54"/>
        <source>Run a therapy session and record it.</source>
        <translation>Run a therapy session and record it.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="56"/>
        <source>Print a patient&apos;s progress report.</source>
        <translation>Print a patient&apos;s progress report.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="57"/>
        <source>Simulate three CANopen EPOS4 drives on a CAN interface.</source>
        <translation>Simulate three CANopen EPOS4 drives on a CAN interface.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="59"/>
        <source>Check the CANopen drives on a CAN interface, or reference them.</source>
        <translation>Check the CANopen drives on a CAN interface, or reference them.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="62"/>
        <source>Demo patient and protocol, one real-time simulated session, and the report.</source>
        <translation>Demo patient and protocol, one real-time simulated session, and the report.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="64"/>
        <source>Accounts: add, list, disable, enable, passwd, policy.</source>
        <translation>Accounts: add, list, disable, enable, passwd, policy.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="66"/>
        <source>The audit trail: list, export (CSV), verify (admins).</source>
        <translation>The audit trail: list, export (CSV), verify (admins).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="69"/>
        <source>The clinic&apos;s name and contact line on the reports: show, set (admins).</source>
        <translation>The clinic&apos;s name and contact line on the reports: show, set (admins).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="105"/>
        <source>Usage: ulel &lt;command&gt; [options]</source>
        <translation>Usage: ulel &lt;command&gt; [options]</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="106"/>
        <source>The ULEL upper-limb exoskeleton therapy station.</source>
        <translation>The ULEL upper-limb exoskeleton therapy station.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="107"/>
        <source>Commands:</source>
        <translation>Commands:</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="113"/>
        <source>Run &apos;ulel &lt;command&gt; --help&apos; for a command&apos;s options.</source>
        <translation>Run &apos;ulel &lt;command&gt; --help&apos; for a command&apos;s options.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="195"/>
        <source>ulel: unknown command &apos;%1&apos;</source>
        <translation>ulel: unknown command &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>ulel::app::AccountsModel</name>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="24"/>
        <source>administrator</source>
        <translation>administrator</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="24"/>
        <source>therapist</source>
        <translation>therapist</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="26"/>
        <source>system account (no log-in)</source>
        <translation>system account (no log-in)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="27"/>
        <source>disabled</source>
        <translation>disabled</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="28"/>
        <source>locked until %1</source>
        <translation>locked until %1</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="29"/>
        <source>active</source>
        <translation>active</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="41"/>
        <source>User name</source>
        <translation>User name</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="43"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="45"/>
        <source>Role</source>
        <translation>Role</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="47"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="49"/>
        <source>Created (UTC)</source>
        <translation>Created (UTC)</translation>
    </message>
</context>
<context>
    <name>ulel::app::AccountsPage</name>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="128"/>
        <location filename="../app/gui/shell/accounts_page.cpp" line="132"/>
        <source>Accounts</source>
        <translation>Accounts</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="133"/>
        <source>Disable the selected account</source>
        <translation>Disable the selected account</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="134"/>
        <source>Enable the selected account</source>
        <translation>Enable the selected account</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="135"/>
        <source>New account</source>
        <translation>New account</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="136"/>
        <source>User name (a-z 0-9 . _ -)</source>
        <translation>User name (a-z 0-9 . _ -)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="137"/>
        <source>Full name</source>
        <translation>Full name</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="138"/>
        <source>Role</source>
        <translation>Role</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="139"/>
        <source>therapist</source>
        <translation>therapist</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="140"/>
        <source>administrator</source>
        <translation>administrator</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="141"/>
        <source>Password (at least 10 characters)</source>
        <translation>Password (at least 10 characters)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="142"/>
        <location filename="../app/gui/shell/accounts_page.cpp" line="146"/>
        <source>Password again</source>
        <translation>Password again</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="143"/>
        <source>Create the account</source>
        <translation>Create the account</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="144"/>
        <source>New password for the selected account</source>
        <translation>New password for the selected account</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="145"/>
        <source>New password</source>
        <translation>New password</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="147"/>
        <source>Set the password</source>
        <translation>Set the password</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="204"/>
        <source>Account %1 created.</source>
        <translation>Account %1 created.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="216"/>
        <location filename="../app/gui/shell/accounts_page.cpp" line="233"/>
        <source>Select an account in the list first.</source>
        <translation>Select an account in the list first.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="221"/>
        <source>Account %1 enabled.</source>
        <translation>Account %1 enabled.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="221"/>
        <source>Account %1 disabled.</source>
        <translation>Account %1 disabled.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="250"/>
        <source>New password set for %1.</source>
        <translation>New password set for %1.</translation>
    </message>
</context>
<context>
    <name>ulel::app::AuditModel</name>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="34"/>
        <source>No.</source>
        <translation>No.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="36"/>
        <source>Time (UTC)</source>
        <translation>Time (UTC)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="38"/>
        <source>Account</source>
        <translation>Account</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="40"/>
        <source>Action</source>
        <translation>Action</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="42"/>
        <source>Subject</source>
        <translation>Subject</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="44"/>
        <source>Details</source>
        <translation>Details</translation>
    </message>
</context>
<context>
    <name>ulel::app::AuditPage</name>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="76"/>
        <location filename="../app/gui/shell/audit_page.cpp" line="81"/>
        <source>Audit trail</source>
        <translation>Audit trail</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="82"/>
        <source>Refresh</source>
        <translation>Refresh</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="83"/>
        <source>Verify the hash chain</source>
        <translation>Verify the hash chain</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="84"/>
        <source>Recomputes every row&apos;s hash, as `ulel audit verify` does.</source>
        <translation>Recomputes every row&apos;s hash, as `ulel audit verify` does.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="127"/>
        <source>audit trail intact: %1 entries, chain head %2</source>
        <translation>audit trail intact: %1 entries, chain head %2</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="132"/>
        <source>audit trail TAMPERED: %1 problem(s) in %2 entries</source>
        <translation>audit trail TAMPERED: %1 problem(s) in %2 entries</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="134"/>
        <source>%1 at row %2: %3</source>
        <translation>%1 at row %2: %3</translation>
    </message>
</context>
<context>
    <name>ulel::app::DeviceConfigsModel</name>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="49"/>
        <source>Built-in default (model card)</source>
        <translation>Built-in default (model card)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="50"/>
        <source>Unreadable configuration: %1</source>
        <translation>Unreadable configuration: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="51"/>
        <source>Custom configuration %1</source>
        <translation>Custom configuration %1</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="67"/>
        <source>Configuration</source>
        <translation>Configuration</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="69"/>
        <source>Sessions</source>
        <translation>Sessions</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="71"/>
        <source>First used (UTC)</source>
        <translation>First used (UTC)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="73"/>
        <source>Last used (UTC)</source>
        <translation>Last used (UTC)</translation>
    </message>
</context>
<context>
    <name>ulel::app::DeviceConfigsPage</name>
    <message>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="51"/>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="54"/>
        <source>Device configurations</source>
        <translation>Device configurations</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="56"/>
        <source>Read-only. Sessions run with the built-in default configuration (the model card&apos;s values) unless an administrator runs one from a file (ulel session run --config FILE; hardware/examples/device-config.json is the default written out). Each session keeps the configuration it ran with; the list shows each one and how many sessions used it.</source>
        <translation>Read-only. Sessions run with the built-in default configuration (the model card&apos;s values) unless an administrator runs one from a file (ulel session run --config FILE; hardware/examples/device-config.json is the default written out). Each session keeps the configuration it ran with; the list shows each one and how many sessions used it.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="90"/>
        <source>Links: l1 %1 m, l2 %2 m, l3 %3 m, l4 %4 m, r3 %5 m. Gravity %6 m/s². Longest session %7 min. Default observer: %8. Reflected motor inertia in the nominal model: %9.</source>
        <translation>Links: l1 %1 m, l2 %2 m, l3 %3 m, l4 %4 m, r3 %5 m. Gravity %6 m/s². Longest session %7 min. Default observer: %8. Reflected motor inertia in the nominal model: %9.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="96"/>
        <source>yes</source>
        <translation>yes</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="96"/>
        <source>no</source>
        <translation>no</translation>
    </message>
</context>
<context>
    <name>ulel::app::DeviceJointsModel</name>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="119"/>
        <source>Joint</source>
        <translation>Joint</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="121"/>
        <source>Limit low (°)</source>
        <translation>Limit low (°)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="123"/>
        <source>Limit high (°)</source>
        <translation>Limit high (°)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="125"/>
        <source>Nominal speed (°/s)</source>
        <translation>Nominal speed (°/s)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="127"/>
        <source>Nominal torque (N·m)</source>
        <translation>Nominal torque (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="129"/>
        <source>Peak torque (N·m)</source>
        <translation>Peak torque (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="131"/>
        <source>Transmission ratio</source>
        <translation>Transmission ratio</translation>
    </message>
</context>
<context>
    <name>ulel::app::LivePlot</name>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="165"/>
        <source>time (s, 0 = now)</source>
        <translation>time (s, 0 = now)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="166"/>
        <source>angle (°)</source>
        <translation>angle (°)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="167"/>
        <source>torque (N·m)</source>
        <translation>torque (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="168"/>
        <source>q measured</source>
        <translation>q measured</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="169"/>
        <source>q_d reference</source>
        <translation>q_d reference</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="170"/>
        <source>u command</source>
        <translation>u command</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="171"/>
        <source>τh estimated</source>
        <translation>τh estimated</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="172"/>
        <location filename="../app/gui/session/live_plot.cpp" line="173"/>
        <source>spasm threshold</source>
        <translation>spasm threshold</translation>
    </message>
</context>
<context>
    <name>ulel::app::LoginScreen</name>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="167"/>
        <location filename="../app/gui/shell/login_screen.cpp" line="170"/>
        <source>Log in</source>
        <translation>Log in</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="168"/>
        <source>User name</source>
        <translation>User name</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="169"/>
        <location filename="../app/gui/shell/login_screen.cpp" line="178"/>
        <source>Password</source>
        <translation>Password</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="171"/>
        <source>Welcome: create the first administrator</source>
        <translation>Welcome: create the first administrator</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="173"/>
        <source>This database has no account yet. The first account is an administrator: it creates the therapists&apos; accounts and sees the audit trail. The password needs at least 10 characters and must not be the user name.</source>
        <translation>This database has no account yet. The first account is an administrator: it creates the therapists&apos; accounts and sees the audit trail. The password needs at least 10 characters and must not be the user name.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="176"/>
        <source>User name (a-z 0-9 . _ -)</source>
        <translation>User name (a-z 0-9 . _ -)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="177"/>
        <source>Full name</source>
        <translation>Full name</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="179"/>
        <source>Password again</source>
        <translation>Password again</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="180"/>
        <source>Also add the demo clinic (sample patients, example protocols, simulated sessions)</source>
        <translation>Also add the demo clinic (sample patients, example protocols, simulated sessions)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="181"/>
        <source>For a first look at the station; not for a clinic&apos;s real database.</source>
        <translation>For a first look at the station; not for a clinic&apos;s real database.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="182"/>
        <source>Create the administrator and log in</source>
        <translation>Create the administrator and log in</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="214"/>
        <location filename="../app/gui/shell/login_screen.cpp" line="244"/>
        <source>Checking the password…</source>
        <translation>Checking the password…</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="244"/>
        <source>Creating the administrator and the demo clinic…</source>
        <translation>Creating the administrator and the demo clinic…</translation>
    </message>
</context>
<context>
    <name>ulel::app::MainWindow</name>
    <message>
        <location filename="../app/gui/main_window.cpp" line="168"/>
        <location filename="../app/gui/main_window.cpp" line="169"/>
        <source>ULEL therapy station</source>
        <translation>ULEL therapy station</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="170"/>
        <source>Log off</source>
        <translation>Log off</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="171"/>
        <source>EMERGENCY STOP (F12)</source>
        <translation>EMERGENCY STOP (F12)</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="172"/>
        <source>Zero torque and brakes at once, then the session stops. Shortcut: F12.</source>
        <translation>Zero torque and brakes at once, then the session stops. Shortcut: F12.</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="173"/>
        <source>Emergency stop</source>
        <translation>Emergency stop</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="182"/>
        <source>Logged in: %1 (%2)</source>
        <translation>Logged in: %1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="184"/>
        <source>Setup mode: no account yet</source>
        <translation>Setup mode: no account yet</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="186"/>
        <source>Nobody logged in</source>
        <translation>Nobody logged in</translation>
    </message>
</context>
<context>
    <name>ulel::app::PatientEditor</name>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="63"/>
        <source>Select a patient in the list, or press &quot;New patient&quot;.</source>
        <translation>Select a patient in the list, or press &quot;New patient&quot;.</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="64"/>
        <source>&amp;ID</source>
        <translation>&amp;ID</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="65"/>
        <source>e.g. hospital number; unique, not case-sensitive</source>
        <translation>e.g. hospital number; unique, not case-sensitive</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="66"/>
        <source>&amp;Name</source>
        <translation>&amp;Name</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="67"/>
        <source>&amp;Birth date</source>
        <translation>&amp;Birth date</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="68"/>
        <source>YYYY-MM-DD (optional)</source>
        <translation>YYYY-MM-DD (optional)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="69"/>
        <source>Se&amp;x</source>
        <translation>Se&amp;x</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="70"/>
        <source>unspecified</source>
        <translation>unspecified</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="70"/>
        <source>female</source>
        <translation>female</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="70"/>
        <source>male</source>
        <translation>male</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="70"/>
        <source>other</source>
        <translation>other</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="72"/>
        <source>&amp;Height (m)</source>
        <translation>&amp;Height (m)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="73"/>
        <location filename="../app/gui/patients/patient_editor.cpp" line="75"/>
        <source>optional, e.g. %1</source>
        <translation>optional, e.g. %1</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="74"/>
        <source>&amp;Mass (kg)</source>
        <translation>&amp;Mass (kg)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="76"/>
        <source>Affected si&amp;de</source>
        <translation>Affected si&amp;de</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="77"/>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="77"/>
        <source>left</source>
        <translation>left</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="77"/>
        <source>right</source>
        <translation>right</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="77"/>
        <source>both</source>
        <translation>both</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="80"/>
        <source>Prescribed range of motion, degrees (flexion positive; leave both empty for no prescription)</source>
        <translation>Prescribed range of motion, degrees (flexion positive; leave both empty for no prescription)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="85"/>
        <source>%1 (°)</source>
        <translation>%1 (°)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="86"/>
        <source>to</source>
        <translation>to</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="87"/>
        <source>minimum</source>
        <translation>minimum</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="88"/>
        <source>maximum</source>
        <translation>maximum</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="89"/>
        <source>%1 minimum, degrees</source>
        <translation>%1 minimum, degrees</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="90"/>
        <source>%1 maximum, degrees</source>
        <translation>%1 maximum, degrees</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="92"/>
        <source>&amp;Spasm sensitivity</source>
        <translation>&amp;Spasm sensitivity</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="93"/>
        <source>low</source>
        <translation>low</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="93"/>
        <source>medium</source>
        <translation>medium</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="93"/>
        <source>high</source>
        <translation>high</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="96"/>
        <source>N&amp;otes</source>
        <translation>N&amp;otes</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="97"/>
        <source>Save</source>
        <translation>Save</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="98"/>
        <source>Discard changes</source>
        <translation>Discard changes</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="99"/>
        <source>Archive</source>
        <translation>Archive</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="101"/>
        <source>Hide the patient from the list and refuse new sessions; every recorded session stays in the reports. Nothing is deleted; Restore undoes it.</source>
        <translation>Hide the patient from the list and refuse new sessions; every recorded session stays in the reports. Nothing is deleted; Restore undoes it.</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="103"/>
        <source>Restore</source>
        <translation>Restore</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="104"/>
        <source>Make the archived patient active again</source>
        <translation>Make the archived patient active again</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="105"/>
        <source>New patient</source>
        <translation>New patient</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="106"/>
        <source>Patient %1</source>
        <translation>Patient %1</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="113"/>
        <source>A session pauses on a spasm above %1 / %2 / %3 N·m (shoulder / elbow / wrist).</source>
        <translation>A session pauses on a spasm above %1 / %2 / %3 N·m (shoulder / elbow / wrist).</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="220"/>
        <location filename="../app/gui/patients/patient_editor.cpp" line="256"/>
        <source>&apos;%1&apos; is not a number</source>
        <translation>&apos;%1&apos; is not a number</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="249"/>
        <source>give both the minimum and the maximum, or leave both empty</source>
        <translation>give both the minimum and the maximum, or leave both empty</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="301"/>
        <source>Patient %1 created.</source>
        <translation>Patient %1 created.</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="310"/>
        <source>Nothing changed.</source>
        <translation>Nothing changed.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/patients/patient_editor.cpp" line="311"/>
        <source>Saved (%n field(s) changed).</source>
        <translation>
            <numerusform>Saved (%n field changed).</numerusform>
            <numerusform>Saved (%n fields changed).</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="352"/>
        <source>Patient archived: no new session can be started; its sessions stay in the reports.</source>
        <translation>Patient archived: no new session can be started; its sessions stay in the reports.</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="353"/>
        <source>Patient restored.</source>
        <translation>Patient restored.</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="364"/>
        <source>Archived since %1: no new session can be started; its sessions stay in the reports.</source>
        <translation>Archived since %1: no new session can be started; its sessions stay in the reports.</translation>
    </message>
</context>
<context>
    <name>ulel::app::PatientTableModel</name>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="19"/>
        <source>never</source>
        <translation>never</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="42"/>
        <source>%1: fewer than two completed sessions with an RTE</source>
        <translation>%1: fewer than two completed sessions with an RTE</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="43"/>
        <source>%1 RTE: %2 % in the last completed session, %3 % in the one before</source>
        <translation>%1 RTE: %2 % in the last completed session, %3 % in the one before</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="50"/>
        <source>%1: fewer than two completed sessions with an MCV</source>
        <translation>%1: fewer than two completed sessions with an MCV</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="51"/>
        <source>%1 MCV: %2 N·m in the last completed session, %3 N·m in the one before</source>
        <translation>%1 MCV: %2 N·m in the last completed session, %3 N·m in the one before</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="105"/>
        <source>better</source>
        <translation>better</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="107"/>
        <source>worse</source>
        <translation>worse</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="109"/>
        <source>steady</source>
        <translation>steady</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="113"/>
        <source>n/a</source>
        <comment>no trend: fewer than two completed sessions with the value</comment>
        <translation>n/a</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="152"/>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="161"/>
        <source>RTE %1</source>
        <translation>RTE %1</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="152"/>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="161"/>
        <source>MCV %1</source>
        <translation>MCV %1</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="154"/>
        <source>%1: RTE %2, MCV %3</source>
        <translation>%1: RTE %2, MCV %3</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="238"/>
        <source>Shoulder
trends</source>
        <translation>Shoulder
trends</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="240"/>
        <source>Elbow
trends</source>
        <translation>Elbow
trends</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="242"/>
        <source>Wrist
trends</source>
        <translation>Wrist
trends</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="185"/>
        <source>%1 (archived)</source>
        <translation>%1 (archived)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="219"/>
        <source>Sessions completed (stopped ones not counted)</source>
        <translation>Sessions completed (stopped ones not counted)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="220"/>
        <source>Date of the last session, whatever its outcome</source>
        <translation>Date of the last session, whatever its outcome</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="222"/>
        <source>Trends of the %1 over the last two completed sessions. RTE (tracking error): lower is better, the arm followed the prescribed motion more closely. MCV (maximal control torque |u|): lower is better, the drive needed less torque to move the limb. The arrow shows the way the value went; steady: within 5 %; n/a: fewer than two completed sessions with the value.</source>
        <translation>Trends of the %1 over the last two completed sessions. RTE (tracking error): lower is better, the arm followed the prescribed motion more closely. MCV (maximal control torque |u|): lower is better, the drive needed less torque to move the limb. The arrow shows the way the value went; steady: within 5 %; n/a: fewer than two completed sessions with the value.</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="230"/>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="232"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="234"/>
        <source>Last
session</source>
        <translation>Last
session</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="236"/>
        <source>Sessions
done</source>
        <translation>Sessions
done</translation>
    </message>
</context>
<context>
    <name>ulel::app::PatientsPage</name>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="159"/>
        <location filename="../app/gui/patients/patients_page.cpp" line="162"/>
        <source>Patients</source>
        <translation>Patients</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="164"/>
        <source>Search by ID or name</source>
        <translation>Search by ID or name</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="165"/>
        <source>Search patients by ID or name</source>
        <translation>Search patients by ID or name</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="166"/>
        <source>Show archived</source>
        <translation>Show archived</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="167"/>
        <source>Also list archived patients (marked &quot;archived&quot;)</source>
        <translation>Also list archived patients (marked &quot;archived&quot;)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="168"/>
        <source>New patient</source>
        <translation>New patient</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="253"/>
        <source>the new patient</source>
        <translation>the new patient</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="253"/>
        <source>the new patient %1</source>
        <translation>the new patient %1</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="254"/>
        <source>the edits of patient %1</source>
        <translation>the edits of patient %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/patients/patients_page.cpp" line="269"/>
        <source>%n patient(s)</source>
        <translation>
            <numerusform>%n patient</numerusform>
            <numerusform>%n patients</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="270"/>
        <source>Matching the search: %1 of %2</source>
        <translation>Matching the search: %1 of %2</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="288"/>
        <source>Example patient</source>
        <translation>Example patient</translation>
    </message>
</context>
<context>
    <name>ulel::app::ProtocolEditor</name>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="119"/>
        <source>Protocol</source>
        <translation>Protocol</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="123"/>
        <source>Identifier</source>
        <translation>Identifier</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="126"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="130"/>
        <source>Notes</source>
        <translation>Notes</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="135"/>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="138"/>
        <source>Order</source>
        <translation>Order</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="145"/>
        <source>Controller</source>
        <translation>Controller</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="150"/>
        <source>Observer</source>
        <translation>Observer</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor_joints.cpp" line="77"/>
        <source>Minimum</source>
        <translation>Minimum</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor_joints.cpp" line="81"/>
        <source>Maximum</source>
        <translation>Maximum</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor_joints.cpp" line="100"/>
        <source>Pace</source>
        <translation>Pace</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="161"/>
        <source>Sets and repetitions</source>
        <translation>Sets and repetitions</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="166"/>
        <source>Repetitions per joint and set</source>
        <translation>Repetitions per joint and set</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="170"/>
        <source>Sets</source>
        <translation>Sets</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="174"/>
        <source>Rest between sets</source>
        <translation>Rest between sets</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="178"/>
        <source>Progressive range (CPM)</source>
        <translation>Progressive range (CPM)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="184"/>
        <source>First excursion</source>
        <translation>First excursion</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="188"/>
        <source>Cycles to the full range</source>
        <translation>Cycles to the full range</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="197"/>
        <source>Rest pose</source>
        <translation>Rest pose</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="199"/>
        <source>The start and the end of the session; joints that do not move hold it.</source>
        <translation>The start and the end of the session; joints that do not move hold it.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="219"/>
        <source>Ramp-in</source>
        <translation>Ramp-in</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="219"/>
        <source>Ramp-out</source>
        <translation>Ramp-out</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="221"/>
        <source>From where the arm is to the start of the exercise.</source>
        <translation>From where the arm is to the start of the exercise.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="222"/>
        <source>From the end of the exercise to the rest pose.</source>
        <translation>From the end of the exercise to the rest pose.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="212"/>
        <source>Shoulder, elbow, wrist</source>
        <translation>Shoulder, elbow, wrist</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="227"/>
        <source>Shortest duration</source>
        <translation>Shortest duration</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="231"/>
        <source>Speed limit</source>
        <translation>Speed limit</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="235"/>
        <source>Acceleration limit</source>
        <translation>Acceleration limit</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="298"/>
        <location filename="../app/gui/protocols/protocol_editor_joints.cpp" line="118"/>
        <source>anatomical (shoulder, elbow, wrist)</source>
        <translation>anatomical (shoulder, elbow, wrist)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor_issues.cpp" line="26"/>
        <source>Refused: </source>
        <translation>Refused: </translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor_issues.cpp" line="27"/>
        <source>For this patient: </source>
        <translation>For this patient: </translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor_issues.cpp" line="36"/>
        <source>For this patient: %1</source>
        <translation>For this patient: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="268"/>
        <source>%1 moves</source>
        <translation>%1 moves</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="269"/>
        <source>Unchecked: the joint does not move and holds its rest-pose angle</source>
        <translation>Unchecked: the joint does not move and holds its rest-pose angle</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="270"/>
        <source>period</source>
        <translation>period</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="271"/>
        <source>peak speed</source>
        <translation>peak speed</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="282"/>
        <source>Unknown name “%1”</source>
        <translation>Unknown name “%1”</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="283"/>
        <source>%1 (in a protocol file: “%2”)</source>
        <translation>%1 (in a protocol file: “%2”)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="291"/>
        <source>sequential</source>
        <translation>sequential</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="292"/>
        <source>simultaneous</source>
        <translation>simultaneous</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="293"/>
        <source>sequential (one joint at a time)</source>
        <translation>sequential (one joint at a time)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="294"/>
        <source>simultaneous (all moving joints together)</source>
        <translation>simultaneous (all moving joints together)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="296"/>
        <source>The first cycle&apos;s excursion, as a share of the prescribed one</source>
        <translation>The first cycle&apos;s excursion, as a share of the prescribed one</translation>
    </message>
</context>
<context>
    <name>ulel::app::ProtocolListModel</name>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="61"/>
        <source>template</source>
        <translation>template</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="73"/>
        <source>Shipped example: use it as the start of a new protocol</source>
        <translation>Shipped example: use it as the start of a new protocol</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="74"/>
        <source>Stored protocol %1</source>
        <translation>Stored protocol %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="82"/>
        <source>Protocol</source>
        <translation>Protocol</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="84"/>
        <source>Identifier</source>
        <translation>Identifier</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="86"/>
        <source>Stored</source>
        <translation>Stored</translation>
    </message>
</context>
<context>
    <name>ulel::app::ProtocolPreview</name>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="169"/>
        <source>Refused, no preview of this version (the faded curves are the last accepted one): %1</source>
        <translation>Refused, no preview of this version (the faded curves are the last accepted one): %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="170"/>
        <source>Refused, no preview: %1</source>
        <translation>Refused, no preview: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="174"/>
        <source>No protocol to preview.</source>
        <translation>No protocol to preview.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="178"/>
        <source>Session %1 min %2 s: ramp-in %3 s, exercise %4 s, ramp-out %5 s (from the rest pose).</source>
        <translation>Session %1 min %2 s: ramp-in %3 s, exercise %4 s, ramp-out %5 s (from the rest pose).</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="187"/>
        <source>Reference position q_d (°)</source>
        <translation>Reference position q_d (°)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="188"/>
        <source>Reference speed (°/s)</source>
        <translation>Reference speed (°/s)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="189"/>
        <source>time (s)</source>
        <translation>time (s)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="190"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="191"/>
        <source>°/s</source>
        <translation>°/s</translation>
    </message>
</context>
<context>
    <name>ulel::app::ProtocolsPage</name>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="233"/>
        <source>Protocols</source>
        <translation>Protocols</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="236"/>
        <source>New from template</source>
        <translation>New from template</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="237"/>
        <source>A new protocol that starts as the selected template</source>
        <translation>A new protocol that starts as the selected template</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="238"/>
        <source>Duplicate</source>
        <translation>Duplicate</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="239"/>
        <source>A new protocol that starts as the one shown (stored protocols are never changed)</source>
        <translation>A new protocol that starts as the one shown (stored protocols are never changed)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="240"/>
        <source>Import JSON…</source>
        <translation>Import JSON…</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="241"/>
        <source>Export JSON…</source>
        <translation>Export JSON…</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="242"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="243"/>
        <source>Assign to patient</source>
        <translation>Assign to patient</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="244"/>
        <source>Unassign</source>
        <translation>Unassign</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="245"/>
        <source>Save protocol</source>
        <translation>Save protocol</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="253"/>
        <source>Choose a template or a stored protocol.</source>
        <translation>Choose a template or a stored protocol.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="256"/>
        <source>Template %1 (read-only): “New from template” makes a protocol of it.</source>
        <translation>Template %1 (read-only): “New from template” makes a protocol of it.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="259"/>
        <source>Stored protocol %1 (read-only): “Duplicate” makes a changed copy.</source>
        <translation>Stored protocol %1 (read-only): “Duplicate” makes a changed copy.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="262"/>
        <source>New protocol, not saved yet.</source>
        <translation>New protocol, not saved yet.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="119"/>
        <source>%1 (copy)</source>
        <translation>%1 (copy)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="126"/>
        <source>Started from %1.</source>
        <translation>Started from %1.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="144"/>
        <source>a protocol with id &apos;%1&apos; already exists</source>
        <translation>a protocol with id &apos;%1&apos; already exists</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="147"/>
        <source>the name must not be empty</source>
        <translation>the name must not be empty</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="159"/>
        <source>Not saved: %1</source>
        <translation>Not saved: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="165"/>
        <source>Saved protocol %1.</source>
        <translation>Saved protocol %1.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="174"/>
        <source>the new protocol %1</source>
        <translation>the new protocol %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="183"/>
        <source>The new protocol was discarded.</source>
        <translation>The new protocol was discarded.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="12"/>
        <source>Import a protocol (JSON)</source>
        <translation>Import a protocol (JSON)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="18"/>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="32"/>
        <source>Protocol files (*.json)</source>
        <translation>Protocol files (*.json)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="18"/>
        <source>All files (*)</source>
        <translation>All files (*)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="26"/>
        <source>Export the protocol (JSON)</source>
        <translation>Export the protocol (JSON)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="49"/>
        <source>Imported protocol %1 from %2.</source>
        <translation>Imported protocol %1 from %2.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="51"/>
        <source>Not imported: %1</source>
        <translation>Not imported: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="59"/>
        <source>Exported protocol %1 to %2.</source>
        <translation>Exported protocol %1 to %2.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="61"/>
        <source>Not exported: %1</source>
        <translation>Not exported: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="17"/>
        <source>Assigned %1 to patient %2.</source>
        <translation>Assigned %1 to patient %2.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="20"/>
        <source>Not assigned: %1</source>
        <translation>Not assigned: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="31"/>
        <source>Protocol %1 is no longer assigned.</source>
        <translation>Protocol %1 is no longer assigned.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="44"/>
        <source>No patient chosen (patients screen): protocols are checked against the device only.</source>
        <translation>No patient chosen (patients screen): protocols are checked against the device only.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="53"/>
        <source>%1 %2° to %3°</source>
        <translation>%1 %2° to %3°</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="56"/>
        <source>%1 (%2). Prescribed range: %3.</source>
        <translation>%1 (%2). Prescribed range: %3.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="59"/>
        <source>none (device limits)</source>
        <translation>none (device limits)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="203"/>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="204"/>
        <source>Not while a session runs</source>
        <translation>Not while a session runs</translation>
    </message>
</context>
<context>
    <name>ulel::app::ReviewPage</name>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="159"/>
        <source>Export the progress report as PDF</source>
        <translation>Export the progress report as PDF</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="160"/>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF documents (*.pdf)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="166"/>
        <source>Export the sessions table as CSV</source>
        <translation>Export the sessions table as CSV</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="166"/>
        <location filename="../app/gui/review/review_page.cpp" line="172"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV files (*.csv)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="171"/>
        <source>Export the session&apos;s series as CSV</source>
        <translation>Export the session&apos;s series as CSV</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="190"/>
        <source>The report could not be read: %1</source>
        <translation>The report could not be read: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="204"/>
        <source>The session could not be read: %1</source>
        <translation>The session could not be read: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="219"/>
        <source>&amp;Patient:</source>
        <translation>&amp;Patient:</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="220"/>
        <source>The patient whose progress is shown (also the station&apos;s current patient).</source>
        <translation>The patient whose progress is shown (also the station&apos;s current patient).</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="221"/>
        <source>Export PDF report…</source>
        <translation>Export PDF report…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="222"/>
        <source>Export sessions CSV…</source>
        <translation>Export sessions CSV…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="223"/>
        <source>Open session detail</source>
        <translation>Open session detail</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="224"/>
        <source>Trends</source>
        <translation>Trends</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="225"/>
        <source>Sessions</source>
        <translation>Sessions</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="226"/>
        <source>Session detail</source>
        <translation>Session detail</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="227"/>
        <source>Therapist&apos;s notes</source>
        <translation>Therapist&apos;s notes</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="234"/>
        <source>No patient chosen.</source>
        <translation>No patient chosen.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="253"/>
        <source>Log in to see progress reports.</source>
        <translation>Log in to see progress reports.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="272"/>
        <source>The patients could not be read: %1</source>
        <translation>The patients could not be read: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="277"/>
        <source>(archived)</source>
        <translation>(archived)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="292"/>
        <source>Reading the report…</source>
        <translation>Reading the report…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="306"/>
        <source>Reading the session&apos;s series…</source>
        <translation>Reading the session&apos;s series…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="45"/>
        <source>setup mode</source>
        <translation>setup mode</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="51"/>
        <source>Writing the PDF report…</source>
        <translation>Writing the PDF report…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="88"/>
        <location filename="../app/gui/review/review_page_export.cpp" line="111"/>
        <source>Writing the CSV file…</source>
        <translation>Writing the CSV file…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="132"/>
        <source>Written: %1</source>
        <translation>Written: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="133"/>
        <source>Not exported: %1</source>
        <translation>Not exported: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="145"/>
        <source>The export was not recorded in the audit trail: %1</source>
        <translation>The export was not recorded in the audit trail: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_notes.cpp" line="23"/>
        <source>%1 — %2 (%3):
%4</source>
        <translation>%1 — %2 (%3):
%4</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_notes.cpp" line="29"/>
        <source>Session notes</source>
        <translation>Session notes</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_notes.cpp" line="39"/>
        <source>no session yet</source>
        <translation>no session yet</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_notes.cpp" line="40"/>
        <source>last on %1</source>
        <translation>last on %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/review/review_page_notes.cpp" line="42"/>
        <source>%1 (%2): %n session(s), %3</source>
        <translation>
            <numerusform>%1 (%2): %n session, %3</numerusform>
            <numerusform>%1 (%2): %n sessions, %3</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="332"/>
        <source>Exports wait until the running session has ended.</source>
        <translation>Exports wait until the running session has ended.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="334"/>
        <source>The clinic&apos;s progress report: patient, sessions, trends, notes.</source>
        <translation>The clinic&apos;s progress report: patient, sessions, trends, notes.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="335"/>
        <source>One row per session, machine-readable.</source>
        <translation>One row per session, machine-readable.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.hpp" line="45"/>
        <source>Review</source>
        <translation>Review</translation>
    </message>
</context>
<context>
    <name>ulel::app::RobotPreCheck</name>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="24"/>
        <source>not ready to switch on</source>
        <translation>not ready to switch on</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="26"/>
        <source>switch on disabled</source>
        <translation>switch on disabled</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="28"/>
        <source>ready to switch on</source>
        <translation>ready to switch on</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="30"/>
        <source>switched on</source>
        <translation>switched on</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="32"/>
        <source>operation enabled</source>
        <translation>operation enabled</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="34"/>
        <source>quick stop active</source>
        <translation>quick stop active</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="36"/>
        <source>fault reaction active</source>
        <translation>fault reaction active</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="38"/>
        <source>fault</source>
        <translation>fault</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="42"/>
        <location filename="../app/gui/session/robot_precheck.cpp" line="59"/>
        <location filename="../app/gui/session/robot_precheck.cpp" line="63"/>
        <source>unknown</source>
        <translation>unknown</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="47"/>
        <source>unknown (heartbeat off)</source>
        <translation>unknown (heartbeat off)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="48"/>
        <source>unknown (no heartbeat)</source>
        <translation>unknown (no heartbeat)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="51"/>
        <source>boot-up</source>
        <translation>boot-up</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="53"/>
        <source>stopped</source>
        <translation>stopped</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="55"/>
        <source>operational</source>
        <translation>operational</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="57"/>
        <source>pre-operational</source>
        <translation>pre-operational</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="64"/>
        <source>PRESSED</source>
        <translation>PRESSED</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="65"/>
        <source>released</source>
        <translation>released</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="71"/>
        <source>node %1 does not answer (%2)</source>
        <translation>node %1 does not answer (%2)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="75"/>
        <source>not a CiA 402 drive (device type %1)</source>
        <translation>not a CiA 402 drive (device type %1)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="78"/>
        <source>its CiA 402 state cannot be read</source>
        <translation>its CiA 402 state cannot be read</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="80"/>
        <source>the drive is in %1</source>
        <translation>the drive is in %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="83"/>
        <source>fault %1 %2</source>
        <translation>fault %1 %2</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="86"/>
        <source>a limit switch is pressed: move the joint off it</source>
        <translation>a limit switch is pressed: move the joint off it</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="93"/>
        <source>Drive %1</source>
        <translation>Drive %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="108"/>
        <source>No real robot on this station: sessions run on the simulated arm.</source>
        <translation>No real robot on this station: sessions run on the simulated arm.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="112"/>
        <source>CANopen drives on the device file&apos;s CAN interface</source>
        <translation>CANopen drives on the device file&apos;s CAN interface</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="114"/>
        <source>CANopen drives on %1</source>
        <translation>CANopen drives on %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="117"/>
        <source>built-in device configuration</source>
        <translation>built-in device configuration</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="118"/>
        <source>device file %1</source>
        <translation>device file %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="121"/>
        <source>the device file&apos;s period</source>
        <translation>the device file&apos;s period</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="122"/>
        <source>%1 ms period</source>
        <translation>%1 ms period</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="130"/>
        <source>The CAN bus %1 does not open: %2. Check the interface (ip link) and the settings, then check again.</source>
        <translation>The CAN bus %1 does not open: %2. Check the interface (ip link) and the settings, then check again.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="136"/>
        <source>The bus cannot carry the session: %1</source>
        <translation>The bus cannot carry the session: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="144"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="146"/>
        <source>bus load %1 % at %2 ms</source>
        <translation>bus load %1 % at %2 ms</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="151"/>
        <source>The robot is not ready (%1 of 3 drives found on %2): %3. Check the drives&apos; power, cabling and faults, then check again.</source>
        <translation>The robot is not ready (%1 of 3 drives found on %2): %3. Check the drives&apos; power, cabling and faults, then check again.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="157"/>
        <source>3 drives ready on %1, %2</source>
        <translation>3 drives ready on %1, %2</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="170"/>
        <source>node %1, %2</source>
        <translation>node %1, %2</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="173"/>
        <source>no device name</source>
        <translation>no device name</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="174"/>
        <source>identity: vendor %1, product %2, firmware %3, serial %4</source>
        <translation>identity: vendor %1, product %2, firmware %3, serial %4</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="177"/>
        <source>NMT %1; CiA 402: %2 (statusword %3)</source>
        <translation>NMT %1; CiA 402: %2 (statusword %3)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="180"/>
        <source>limit switches: negative %1, positive %2; %3</source>
        <translation>limit switches: negative %1, positive %2; %3</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="183"/>
        <source>no fault</source>
        <translation>no fault</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="187"/>
        <source>position referenced</source>
        <translation>position referenced</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="188"/>
        <source>position not referenced</source>
        <translation>position not referenced</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="189"/>
        <source>position referenced at the session&apos;s start (incremental encoder)</source>
        <translation>position referenced at the session&apos;s start (incremental encoder)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="209"/>
        <source>every drive is referenced since its power-on</source>
        <translation>every drive is referenced since its power-on</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="210"/>
        <source>shoulder %1°, elbow %2°, wrist %3°</source>
        <translation>shoulder %1°, elbow %2°, wrist %3°</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="216"/>
        <source>%1 not referenced: referenced at Start at the confirmed reference pose (%2)</source>
        <translation>%1 not referenced: referenced at Start at the confirmed reference pose (%2)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="220"/>
        <source>%1 not referenced (incremental encoders): place the exoskeleton at its reference pose (%2) and confirm it above</source>
        <translation>%1 not referenced (incremental encoders): place the exoskeleton at its reference pose (%2) and confirm it above</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="231"/>
        <source>Reading the drive…</source>
        <translation>Reading the drive…</translation>
    </message>
</context>
<context>
    <name>ulel::app::SessionAlarmModel</name>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="129"/>
        <source>Safety trip</source>
        <translation>Safety trip</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="131"/>
        <source>Spasm</source>
        <translation>Spasm</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="133"/>
        <source>Storage fault</source>
        <translation>Storage fault</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="135"/>
        <source>Timing</source>
        <translation>Timing</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="157"/>
        <source>%1 at %2 s: %3</source>
        <translation>%1 at %2 s: %3</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="158"/>
        <source>%1 (acknowledged)</source>
        <translation>%1 (acknowledged)</translation>
    </message>
</context>
<context>
    <name>ulel::app::SessionDetailView</name>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="241"/>
        <source>Safety trip</source>
        <translation>Safety trip</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="245"/>
        <source>Alarm</source>
        <translation>Alarm</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="249"/>
        <source>Command</source>
        <translation>Command</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="252"/>
        <source>Phase</source>
        <translation>Phase</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="255"/>
        <source>Information</source>
        <translation>Information</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="273"/>
        <source>No timing statistics were stored for this session.</source>
        <translation>No timing statistics were stored for this session.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="279"/>
        <source>yes</source>
        <translation>yes</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="279"/>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="281"/>
        <source>Cycle latency p50 / p99 / p99.9 / max: %1 / %2 / %3 / %4 µs</source>
        <translation>Cycle latency p50 / p99 / p99.9 / max: %1 / %2 / %3 / %4 µs</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="284"/>
        <source>Compute time p50 / p99 / max: %1 / %2 / %3 µs</source>
        <translation>Compute time p50 / p99 / max: %1 / %2 / %3 µs</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="287"/>
        <source>Cycles: %1; overruns: %2</source>
        <translation>Cycles: %1; overruns: %2</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="289"/>
        <source>Dropped telemetry samples: %1; dropped events: %2</source>
        <translation>Dropped telemetry samples: %1; dropped events: %2</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="292"/>
        <source>Real-time scheduling: %1; memory locked: %2</source>
        <translation>Real-time scheduling: %1; memory locked: %2</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="296"/>
        <source>Reset zoom</source>
        <translation>Reset zoom</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="297"/>
        <source>Export series CSV…</source>
        <translation>Export series CSV…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="298"/>
        <source>Drag a rectangle on a chart to zoom in; the time axis of the three charts follows.</source>
        <translation>Drag a rectangle on a chart to zoom in; the time axis of the three charts follows.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="299"/>
        <source>Events</source>
        <translation>Events</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="300"/>
        <source>Timing</source>
        <translation>Timing</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="301"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="301"/>
        <source>Kind</source>
        <translation>Kind</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="301"/>
        <source>Event</source>
        <translation>Event</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="302"/>
        <source>Joint angle q (solid) and reference q_d (dashed), degrees</source>
        <translation>Joint angle q (solid) and reference q_d (dashed), degrees</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="303"/>
        <source>Torque command u (N·m)</source>
        <translation>Torque command u (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="303"/>
        <source>Estimated interaction torque τh (N·m)</source>
        <translation>Estimated interaction torque τh (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="308"/>
        <source>session time (s)</source>
        <translation>session time (s)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="311"/>
        <source>%1 reference</source>
        <translation>%1 reference</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="315"/>
        <source>No session chosen: double-click a session in the sessions table.</source>
        <translation>No session chosen: double-click a session in the sessions table.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="320"/>
        <source>Session %1 — %2 — %3 — %4, %5 — %6 stored samples</source>
        <translation>Session %1 — %2 — %3 — %4, %5 — %6 stored samples</translation>
    </message>
</context>
<context>
    <name>ulel::app::SessionPage</name>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="353"/>
        <source>Session</source>
        <translation>Session</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="354"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="355"/>
        <source>Protocol</source>
        <translation>Protocol</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="356"/>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="109"/>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="357"/>
        <source>Simulated arm (training, demonstration)</source>
        <translation>Simulated arm (training, demonstration)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="359"/>
        <location filename="../app/gui/session/session_robot_panel.cpp" line="40"/>
        <source>The station&apos;s robot (CANopen drives)</source>
        <translation>The station&apos;s robot (CANopen drives)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="360"/>
        <source>An administrator sets the station&apos;s real robot in the settings.</source>
        <translation>An administrator sets the station&apos;s real robot in the settings.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="361"/>
        <source>Real robot</source>
        <translation>Real robot</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="363"/>
        <source>Set by an administrator in the settings.</source>
        <translation>Set by an administrator in the settings.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="364"/>
        <source>Check the robot</source>
        <translation>Check the robot</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="366"/>
        <source>Reads every drive (identity, NMT and CiA 402 state, limit switches, faults) without moving anything</source>
        <translation>Reads every drive (identity, NMT and CiA 402 state, limit switches, faults) without moving anything</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="367"/>
        <source>Checking the robot</source>
        <translation>Checking the robot</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="368"/>
        <source>At the reference pose</source>
        <translation>At the reference pose</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="370"/>
        <source>Tick when the exoskeleton stands at its reference pose: drives not yet referenced since their power-on are referenced there at Start (this session only)</source>
        <translation>Tick when the exoskeleton stands at its reference pose: drives not yet referenced since their power-on are referenced there at Start (this session only)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="372"/>
        <source>Simulated arm</source>
        <translation>Simulated arm</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="373"/>
        <source>The patient&apos;s height and mass</source>
        <translation>The patient&apos;s height and mass</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="374"/>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="375"/>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="376"/>
        <source>No arm</source>
        <translation>No arm</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="378"/>
        <source>A or B (the thesis&apos;s subjects), the patient&apos;s height and mass, no arm, or height,mass such as 1.75,70</source>
        <translation>A or B (the thesis&apos;s subjects), the patient&apos;s height and mass, no arm, or height,mass such as 1.75,70</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="380"/>
        <source>Spasticity (N·m·s/rad)</source>
        <translation>Spasticity (N·m·s/rad)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="381"/>
        <source>Stretch-reflex gain of the simulated arm above 0.3 rad/s; 0: none</source>
        <translation>Stretch-reflex gain of the simulated arm above 0.3 rad/s; 0: none</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="382"/>
        <source>Simulated spasms</source>
        <translation>Simulated spasms</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="383"/>
        <source>e.g. 12:elbow:4 (s:joint:N·m[:s])</source>
        <translation>e.g. 12:elbow:4 (s:joint:N·m[:s])</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="385"/>
        <source>Spasms the simulated arm makes, separated by spaces: time s, joint, torque N·m, optionally duration s</source>
        <translation>Spasms the simulated arm makes, separated by spaces: time s, joint, torque N·m, optionally duration s</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="387"/>
        <source>Pre-check</source>
        <translation>Pre-check</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="388"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="389"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="390"/>
        <source>Resume</source>
        <translation>Resume</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="391"/>
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="392"/>
        <source>Controlled stop: the arm returns to the rest pose, then the brakes engage</source>
        <translation>Controlled stop: the arm returns to the rest pose, then the brakes engage</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="393"/>
        <source>EMERGENCY STOP (F12)</source>
        <translation>EMERGENCY STOP (F12)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="394"/>
        <source>Zero torque and brakes at once, then the session stops. Shortcut: F12.</source>
        <translation>Zero torque and brakes at once, then the session stops. Shortcut: F12.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="395"/>
        <source>Emergency stop</source>
        <translation>Emergency stop</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="396"/>
        <source>Alarms</source>
        <translation>Alarms</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="397"/>
        <source>Acknowledge</source>
        <translation>Acknowledge</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="398"/>
        <source>Acknowledge all</source>
        <translation>Acknowledge all</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="399"/>
        <source>Timing</source>
        <translation>Timing</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="400"/>
        <source>Outcome</source>
        <translation>Outcome</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="401"/>
        <source>Therapist&apos;s &amp;note on this session (in the progress report):</source>
        <translation>Therapist&apos;s &amp;note on this session (in the progress report):</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="402"/>
        <source>How the patient tolerated the exercise, pain, fatigue, what to change next time…</source>
        <translation>How the patient tolerated the exercise, pain, fatigue, what to change next time…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="403"/>
        <source>Save note</source>
        <translation>Save note</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="404"/>
        <source>RTE (%)</source>
        <translation>RTE (%)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="404"/>
        <source>MCV (N·m)</source>
        <translation>MCV (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="404"/>
        <source>τh RMS (N·m)</source>
        <translation>τh RMS (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="404"/>
        <source>τh peak (N·m)</source>
        <translation>τh peak (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_setup_form.cpp" line="38"/>
        <source>The patients and protocols could not be read: %1</source>
        <translation>The patients and protocols could not be read: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="49"/>
        <source>The station&apos;s robot settings: %1</source>
        <translation>The station&apos;s robot settings: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="55"/>
        <source>Referencing</source>
        <translation>Referencing</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="68"/>
        <source>Simulated spasms: %1</source>
        <translation>Simulated spasms: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="73"/>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="86"/>
        <source>Checking the database…</source>
        <translation>Checking the database…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="106"/>
        <source>Access</source>
        <translation>Access</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="107"/>
        <source>Range</source>
        <translation>Range</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="108"/>
        <source>Duration</source>
        <translation>Duration</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="112"/>
        <source>Database</source>
        <translation>Database</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="114"/>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="115"/>
        <source>NOT READY</source>
        <translation>NOT READY</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="116"/>
        <source>checking</source>
        <translation>checking</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="118"/>
        <source>%1 — %2: %3</source>
        <translation>%1 — %2: %3</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="118"/>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="62"/>
        <source>The pre-check has not passed: the session cannot start.</source>
        <translation>The pre-check has not passed: the session cannot start.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="78"/>
        <source>Starting the robot: the drives are switched on with their brakes on; nothing moves yet.</source>
        <translation>Starting the robot: the drives are switched on with their brakes on; nothing moves yet.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="79"/>
        <source>Preparing the session…</source>
        <translation>Preparing the session…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="116"/>
        <source>The session was not started: the therapist logged off while the robot started up.</source>
        <translation>The session was not started: the therapist logged off while the robot started up.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="96"/>
        <source>The robot is not ready: %1</source>
        <translation>The robot is not ready: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="106"/>
        <source>The session could not be prepared: %1</source>
        <translation>The session could not be prepared: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="150"/>
        <source>unknown error</source>
        <translation>unknown error</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/session/session_run_controls.cpp" line="216"/>
        <source>The display missed %n telemetry samples</source>
        <translation>
            <numerusform>The display missed %n telemetry samples</numerusform>
            <numerusform>The display missed %n telemetry samples</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="237"/>
        <source>Stopping the robot…</source>
        <translation>Stopping the robot…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="238"/>
        <source>Saving the session…</source>
        <translation>Saving the session…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="256"/>
        <source>The end of the session could not be stored: %1. The next start of the station marks it interrupted.</source>
        <translation>The end of the session could not be stored: %1. The next start of the station marks it interrupted.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="32"/>
        <source>Completed</source>
        <translation>Completed</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="35"/>
        <source>Stopped</source>
        <translation>Stopped</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="38"/>
        <source>Faulted</source>
        <translation>Faulted</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="56"/>
        <source>Session %1: %2 after %3 s.</source>
        <translation>Session %1: %2 after %3 s.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="57"/>
        <source>Reason: %1</source>
        <translation>Reason: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="85"/>
        <source>Saved at %1.</source>
        <translation>Saved at %1.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="274"/>
        <source>The pre-check has not passed</source>
        <translation>The pre-check has not passed</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="296"/>
        <source>Phase: %1</source>
        <translation>Phase: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="300"/>
        <source>Set %1 of %2, repetition %3 of %4 (%5)</source>
        <translation>Set %1 of %2, repetition %3 of %4 (%5)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="306"/>
        <source>Set %1 of %2, repetition %3 of %4</source>
        <translation>Set %1 of %2, repetition %3 of %4</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="308"/>
        <source>Set %1 of %2: rest</source>
        <translation>Set %1 of %2: rest</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="310"/>
        <source>Sets: %1, repetitions: %2</source>
        <translation>Sets: %1, repetitions: %2</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="312"/>
        <source>Time left: about %1 (min:s)</source>
        <translation>Time left: about %1 (min:s)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="314"/>
        <source>Phase: session over</source>
        <translation>Phase: session over</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="314"/>
        <source>Phase: no session</source>
        <translation>Phase: no session</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="316"/>
        <source>Planned: %1 (min:s)</source>
        <translation>Planned: %1 (min:s)</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/session/session_run_controls.cpp" line="321"/>
        <source>%n alarm(s) waiting for acknowledgement</source>
        <translation>
            <numerusform>%n alarm waiting for acknowledgement</numerusform>
            <numerusform>%n alarms waiting for acknowledgement</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="322"/>
        <source>No alarm waiting</source>
        <translation>No alarm waiting</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="328"/>
        <source>Display: %1 samples shown, %2 missed; events dropped: %3. Clock: %4.</source>
        <translation>Display: %1 samples shown, %2 missed; events dropped: %3. Clock: %4.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="332"/>
        <source>real time (1 kHz)</source>
        <translation>real time (1 kHz)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="332"/>
        <source>lockstep (test)</source>
        <translation>lockstep (test)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="335"/>
        <source>%1 cycles, %2 overruns; wake-up latency p99 %3 µs, max %4 µs; compute p50 %5 µs, max %6 µs; telemetry samples dropped: %7, events dropped: %8; display samples shown: %9.</source>
        <translation>%1 cycles, %2 overruns; wake-up latency p99 %3 µs, max %4 µs; compute p50 %5 µs, max %6 µs; telemetry samples dropped: %7, events dropped: %8; display samples shown: %9.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="345"/>
        <source>No session yet.</source>
        <translation>No session yet.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page_tour.cpp" line="88"/>
        <source>Tolerated the exercise well; no pain reported. Slight fatigue in the last set.</source>
        <translation>Tolerated the exercise well; no pain reported. Slight fatigue in the last set.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.hpp" line="78"/>
        <source>Run session</source>
        <translation>Run session</translation>
    </message>
</context>
<context>
    <name>ulel::app::SessionPreCheck</name>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="31"/>
        <source>Not checked: see above</source>
        <translation>Not checked: see above</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="34"/>
        <source>Nobody is logged in</source>
        <translation>Nobody is logged in</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="38"/>
        <source>%1 may run sessions</source>
        <translation>%1 may run sessions</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="48"/>
        <source>Choose a patient</source>
        <translation>Choose a patient</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="49"/>
        <source>Choose a protocol</source>
        <translation>Choose a protocol</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="77"/>
        <source>Within the device&apos;s range and the range prescribed for %1</source>
        <translation>Within the device&apos;s range and the range prescribed for %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="91"/>
        <source>About %1 (min:s): ramp-in %2 s, exercise %3 s, ramp-out %4 s</source>
        <translation>About %1 (min:s): ramp-in %2 s, exercise %3 s, ramp-out %4 s</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="111"/>
        <source>Checking the robot on %1…</source>
        <translation>Checking the robot on %1…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="123"/>
        <source>Simulated arm ready (%1 m, %2 kg)</source>
        <translation>Simulated arm ready (%1 m, %2 kg)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="126"/>
        <source>Simulated robot ready (no arm)</source>
        <translation>Simulated robot ready (no arm)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="155"/>
        <source>Database sound and writable</source>
        <translation>Database sound and writable</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="156"/>
        <source>Database not usable: %1</source>
        <translation>Database not usable: %1</translation>
    </message>
</context>
<context>
    <name>ulel::app::SessionsTableModel</name>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="44"/>
        <source>Withheld: %1</source>
        <translation>Withheld: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="105"/>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="107"/>
        <source>Protocol</source>
        <translation>Protocol</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="109"/>
        <source>Therapist</source>
        <translation>Therapist</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="111"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="113"/>
        <source>Duration</source>
        <translation>Duration</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="115"/>
        <source>Samples</source>
        <translation>Samples</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="122"/>
        <source>%1 %2
(%3)</source>
        <translation>%1 %2
(%3)</translation>
    </message>
</context>
<context>
    <name>ulel::app::SettingsPage</name>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="151"/>
        <location filename="../app/gui/shell/settings_page.cpp" line="154"/>
        <source>Settings</source>
        <translation>Settings</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="155"/>
        <source>Language</source>
        <translation>Language</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="156"/>
        <source>Automatic log-off after inactivity</source>
        <translation>Automatic log-off after inactivity</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="157"/>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="158"/>
        <source>Recording rate of the stored series</source>
        <translation>Recording rate of the stored series</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="159"/>
        <source>100 Hz (every 10th control cycle)</source>
        <translation>100 Hz (every 10th control cycle)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="160"/>
        <source>1000 Hz (every control cycle, lossless)</source>
        <translation>1000 Hz (every control cycle, lossless)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="161"/>
        <source>Units</source>
        <translation>Units</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="163"/>
        <source>Angles in degrees (°), speeds in degrees per second (°/s), torques in N·m. Fixed: the station computes in SI units and always shows degrees.</source>
        <translation>Angles in degrees (°), speeds in degrees per second (°/s), torques in N·m. Fixed: the station computes in SI units and always shows degrees.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="166"/>
        <source>Changes apply at once and are kept for your user account on this computer. The log-off never happens while a session runs.</source>
        <translation>Changes apply at once and are kept for your user account on this computer. The log-off never happens while a session runs.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="168"/>
        <source>Clinic (the header of every progress report)</source>
        <translation>Clinic (the header of every progress report)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="169"/>
        <source>Clinic name</source>
        <translation>Clinic name</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="170"/>
        <source>Address and phone</source>
        <translation>Address and phone</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="171"/>
        <source>e.g. Rehabilitation Centre Saint-Jacques</source>
        <translation>e.g. Rehabilitation Centre Saint-Jacques</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="172"/>
        <source>one line, e.g. 12 rue des Lilas, Lyon · 04 72 00 00 00</source>
        <translation>one line, e.g. 12 rue des Lilas, Lyon · 04 72 00 00 00</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="173"/>
        <source>Save clinic</source>
        <translation>Save clinic</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="175"/>
        <source>Kept in the station&apos;s database: the PDF reports of every user, and of &apos;ulel report --pdf&apos;, show it.</source>
        <translation>Kept in the station&apos;s database: the PDF reports of every user, and of &apos;ulel report --pdf&apos;, show it.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="177"/>
        <source>Only an administrator can change the clinic.</source>
        <translation>Only an administrator can change the clinic.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="178"/>
        <source>Robot of this station</source>
        <translation>Robot of this station</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="179"/>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="180"/>
        <source>Simulated arm only (no real robot)</source>
        <translation>Simulated arm only (no real robot)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="181"/>
        <source>CANopen drives on a CAN interface</source>
        <translation>CANopen drives on a CAN interface</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="182"/>
        <source>CAN interface</source>
        <translation>CAN interface</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="183"/>
        <source>e.g. can0 (empty: the device file&apos;s, else can0)</source>
        <translation>e.g. can0 (empty: the device file&apos;s, else can0)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="184"/>
        <source>Device configuration file</source>
        <translation>Device configuration file</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="185"/>
        <source>e.g. /etc/ulel/device-config.json (empty: the built-in default)</source>
        <translation>e.g. /etc/ulel/device-config.json (empty: the built-in default)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="186"/>
        <source>Control period</source>
        <translation>Control period</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="187"/>
        <source>The device file&apos;s (else 1 ms)</source>
        <translation>The device file&apos;s (else 1 ms)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="189"/>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="190"/>
        <source>Save robot</source>
        <translation>Save robot</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="192"/>
        <source>Not while a session runs.</source>
        <translation>Not while a session runs.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="194"/>
        <source>Checked as a session uses it, then kept on this computer. The Run-session screen offers it and checks the drives before every session.</source>
        <translation>Checked as a session uses it, then kept on this computer. The Run-session screen offers it and checks the drives before every session.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="196"/>
        <source>Only an administrator can change the station&apos;s robot.</source>
        <translation>Only an administrator can change the station&apos;s robot.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="258"/>
        <source>Checking the device file and saving…</source>
        <translation>Checking the device file and saving…</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="265"/>
        <source>Not saved: %1</source>
        <translation>Not saved: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="285"/>
        <source>unexpected error</source>
        <translation>unexpected error</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="298"/>
        <source>Saved: %1. The device file is approved: therapists may run sessions on it. After any change to the file, save it here again.</source>
        <translation>Saved: %1. The device file is approved: therapists may run sessions on it. After any change to the file, save it here again.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="302"/>
        <source>Saved: %1.</source>
        <translation>Saved: %1.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="303"/>
        <source>Saved: sessions on this station run on the simulated arm only.</source>
        <translation>Saved: sessions on this station run on the simulated arm only.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="340"/>
        <source>Saved: the reports are headed “%1”.</source>
        <translation>Saved: the reports are headed “%1”.</translation>
    </message>
</context>
<context>
    <name>ulel::app::UnsavedBanner</name>
    <message>
        <location filename="../app/gui/unsaved_banner.cpp" line="74"/>
        <source>Unsaved changes: %1. Save them, discard them, or keep editing?</source>
        <translation>Unsaved changes: %1. Save them, discard them, or keep editing?</translation>
    </message>
    <message>
        <location filename="../app/gui/unsaved_banner.cpp" line="75"/>
        <source>Save</source>
        <translation>Save</translation>
    </message>
    <message>
        <location filename="../app/gui/unsaved_banner.cpp" line="76"/>
        <source>Discard</source>
        <translation>Discard</translation>
    </message>
    <message>
        <location filename="../app/gui/unsaved_banner.cpp" line="77"/>
        <source>Keep editing</source>
        <translation>Keep editing</translation>
    </message>
</context>
<context>
    <name>ulel::cli</name>
    <message>
        <location filename="../app/main.cpp" line="181"/>
        <location filename="../app/main.cpp" line="185"/>
        <location filename="../app/main.cpp" line="190"/>
        <source>ulel %1: error: %2</source>
        <translation>ulel %1: error: %2</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="59"/>
        <source>List the audit trail, oldest first (admins only).</source>
        <translation>List the audit trail, oldest first (admins only).</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="60"/>
        <source>Only entries at or after this UTC date or time (YYYY-MM-DD[THH:MM...]).</source>
        <translation>Only entries at or after this UTC date or time (YYYY-MM-DD[THH:MM...]).</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="61"/>
        <location filename="../app/cli/audit_command.cpp" line="88"/>
        <source>Only entries by this account.</source>
        <translation>Only entries by this account.</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="63"/>
        <source>Print JSON: a list of objects with &quot;id&quot;, &quot;at&quot;, &quot;actor&quot;, &quot;action&quot;, &quot;subject&quot;, ...</source>
        <translation>Print JSON: a list of objects with &quot;id&quot;, &quot;at&quot;, &quot;actor&quot;, &quot;action&quot;, &quot;subject&quot;, ...</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="68"/>
        <source>no audit entries
</source>
        <translation>no audit entries
</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="84"/>
        <source>Export the audit trail as CSV (admins only): id, at, actor, therapist_id, action, subject, details,
prev_hash, hash. Prints the chain&apos;s head hash: keep it to check the trail later.</source>
        <translation>Export the audit trail as CSV (admins only): id, at, actor, therapist_id, action, subject, details,
prev_hash, hash. Prints the chain&apos;s head hash: keep it to check the trail later.</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="86"/>
        <source>The CSV file to write.</source>
        <translation>The CSV file to write.</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="87"/>
        <source>Only entries at or after this UTC date or time.</source>
        <translation>Only entries at or after this UTC date or time.</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="90"/>
        <source>--out FILE is required</source>
        <translation>--out FILE is required</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="109"/>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>cannot write &apos;%1&apos;: %2</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/cli/audit_command.cpp" line="112"/>
        <source>exported %n entries to %1; chain head %2 (%3 entries)
</source>
        <translation>
            <numerusform>exported %n entry to %1; chain head %2 (%3 entries)
</numerusform>
            <numerusform>exported %n entries to %1; chain head %2 (%3 entries)
</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="120"/>
        <source>Recompute the audit trail&apos;s hash chain (admins only). Exit 0 if intact; 3 if rows were edited,
inserted or deleted, each listed.</source>
        <translation>Recompute the audit trail&apos;s hash chain (admins only). Exit 0 if intact; 3 if rows were edited,
inserted or deleted, each listed.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/cli/audit_command.cpp" line="126"/>
        <source>audit trail intact: %n entries, chain head %1
</source>
        <translation>
            <numerusform>audit trail intact: %n entry, chain head %1
</numerusform>
            <numerusform>audit trail intact: %n entries, chain head %1
</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../app/cli/audit_command.cpp" line="130"/>
        <source>audit trail TAMPERED: %n problem(s) in %1 entries
</source>
        <translation>
            <numerusform>audit trail TAMPERED: %n problem in %1 entries
</numerusform>
            <numerusform>audit trail TAMPERED: %n problems in %1 entries
</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="133"/>
        <source>  %1 at row %2: %3
</source>
        <translation>  %1 at row %2: %3
</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="143"/>
        <source>usage: ulel audit list|export|verify [options]</source>
        <translation>usage: ulel audit list|export|verify [options]</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="57"/>
        <source>%1 (see &apos;%2 --help&apos;)</source>
        <translation>%1 (see &apos;%2 --help&apos;)</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="73"/>
        <source>unknown %1 command &apos;%2&apos;; %3</source>
        <translation>unknown %1 command &apos;%2&apos;; %3</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="81"/>
        <source>--%1 expects a number, got &apos;%2&apos;</source>
        <translation>--%1 expects a number, got &apos;%2&apos;</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="88"/>
        <source>--%1 expects an integer, got &apos;%2&apos;</source>
        <translation>--%1 expects an integer, got &apos;%2&apos;</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="96"/>
        <source>--%1 expects three comma-separated numbers (shoulder,elbow,wrist), got &apos;%2&apos;</source>
        <translation>--%1 expects three comma-separated numbers (shoulder,elbow,wrist), got &apos;%2&apos;</translation>
    </message>
    <message>
        <location filename="../app/cli/database_option.cpp" line="31"/>
        <source>ulel: session %1 was cut short and is now marked interrupted
</source>
        <translation>ulel: session %1 was cut short and is now marked interrupted
</translation>
    </message>
    <message>
        <location filename="../app/cli/database_option.cpp" line="13"/>
        <source>Database file (default: %1).</source>
        <translation>Database file (default: %1).</translation>
    </message>
    <message>
        <location filename="../app/cli/database_option.cpp" line="23"/>
        <source>there is no database at &apos;%1&apos; (it is created by a command that adds data: %2)</source>
        <translation>there is no database at &apos;%1&apos; (it is created by a command that adds data: %2)</translation>
    </message>
    <message>
        <location filename="../app/cli/demo_command.cpp" line="26"/>
        <source>Demo: create the patient DEMO-1 and the protocol demo-elbow if missing, run one simulated session
(real-time paced unless --lockstep) and print the progress report.</source>
        <translation>Demo: create the patient DEMO-1 and the protocol demo-elbow if missing, run one simulated session
(real-time paced unless --lockstep) and print the progress report.</translation>
    </message>
    <message>
        <location filename="../app/cli/demo_command.cpp" line="30"/>
        <source>Run the session as fast as possible instead of in real time.</source>
        <translation>Run the session as fast as possible instead of in real time.</translation>
    </message>
    <message>
        <location filename="../app/cli/demo_command.cpp" line="42"/>
        <source>this database has no accounts yet: the demo runs as &apos;demo&apos; without --user</source>
        <translation>this database has no accounts yet: the demo runs as &apos;demo&apos; without --user</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="39"/>
        <source>node %1: %2, %3, brake %4, joint torque %5 N·m (motor or brake), set-point %6
</source>
        <translation>node %1: %2, %3, brake %4, joint torque %5 N·m (motor or brake), set-point %6
</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="43"/>
        <source>engaged</source>
        <comment>brake</comment>
        <translation>engaged</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="43"/>
        <source>released</source>
        <comment>brake</comment>
        <translation>released</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="60"/>
        <source>injected %1 on node %2
</source>
        <translation>injected %1 on node %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="64"/>
        <source>ulel drives: %1
</source>
        <translation>ulel drives: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="72"/>
        <source>--nodes: expected three node ids, e.g. 1,2,3</source>
        <translation>--nodes: expected three node ids, e.g. 1,2,3</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="77"/>
        <source>--nodes: node id %1 is outside 1..127</source>
        <translation>--nodes: node id %1 is outside 1..127</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="80"/>
        <source>--nodes: node id %1 appears twice</source>
        <translation>--nodes: node id %1 appears twice</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="90"/>
        <source>ulel drives simulate: answer as three maxon EPOS4 (cyclic synchronous torque) or EPOS2 (current mode)
drives (CiA 301/402)
on a CAN interface, with the simulated plant behind them. Each SYNC advances the plant by one
period. Runs until SIGINT/SIGTERM or --duration-s.</source>
        <translation>ulel drives simulate: answer as three maxon EPOS4 (cyclic synchronous torque) or EPOS2 (current mode)
drives (CiA 301/402)
on a CAN interface, with the simulated plant behind them. Each SYNC advances the plant by one
period. Runs until SIGINT/SIGTERM or --duration-s.</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="95"/>
        <source>The action (simulate).</source>
        <translation>The action (simulate).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="96"/>
        <location filename="../app/cli/hardware_command.cpp" line="36"/>
        <source>CAN interface (can0, vcan0).</source>
        <translation>CAN interface (can0, vcan0).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="97"/>
        <location filename="../app/cli/hardware_command.cpp" line="37"/>
        <source>Node ids of the shoulder, elbow and wrist drives.</source>
        <translation>Node ids of the shoulder, elbow and wrist drives.</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="98"/>
        <source>The master&apos;s SYNC period, ms (the plant&apos;s step).</source>
        <translation>The master&apos;s SYNC period, ms (the plant&apos;s step).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="99"/>
        <source>Node id of the master&apos;s heartbeat.</source>
        <translation>Node id of the master&apos;s heartbeat.</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="100"/>
        <source>Heartbeat period 0x1017 after a reset, ms (0: off until the master sets it).</source>
        <translation>Heartbeat period 0x1017 after a reset, ms (0: off until the master sets it).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="102"/>
        <source>Stop after this many seconds (0: until a signal).</source>
        <translation>Stop after this many seconds (0: until a signal).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="103"/>
        <location filename="../app/cli/session_command.cpp" line="57"/>
        <location filename="../app/cli/simulate_command.cpp" line="89"/>
        <source>Device configuration file (JSON).</source>
        <translation>Device configuration file (JSON).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="106"/>
        <source>Drive profile: epos4 (cyclic synchronous torque, 0x6071) or epos2 (maxon current mode -3, 0x2030 mA), for all three drives or per drive (e.g. epos2,epos2,epos4).</source>
        <translation>Drive profile: epos4 (cyclic synchronous torque, 0x6071) or epos2 (maxon current mode -3, 0x2030 mA), for all three drives or per drive (e.g. epos2,epos2,epos4).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="110"/>
        <source>Simulated arm behind the drives: none, A, B or H,M (height m, mass kg).</source>
        <translation>Simulated arm behind the drives: none, A, B or H,M (height m, mass kg).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="111"/>
        <source>Spastic stretch-reflex gain of the simulated arm, N·m·s/rad.</source>
        <translation>Spastic stretch-reflex gain of the simulated arm, N·m·s/rad.</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="114"/>
        <source>Inject a failure AT_S seconds after the start: heartbeat-loss, emcy, fault, bus-off, tpdo-missing, tpdo-late, tx-stall, sdo-abort, homing-error or clear, on NODE (default: the first). Repeatable. The same KIND[:NODE] on a stdin line injects it at once; `status` prints the drives.</source>
        <translation>Inject a failure AT_S seconds after the start: heartbeat-loss, emcy, fault, bus-off, tpdo-missing, tpdo-late, tx-stall, sdo-abort, homing-error or clear, on NODE (default: the first). Repeatable. The same KIND[:NODE] on a stdin line injects it at once; `status` prints the drives.</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="120"/>
        <source>Step on the SYNC clock: one period per SYNC while SYNCs arrive (heartbeats, transitions and --fail times then follow the master&apos;s cycles: for `ulel session run --backend canopen --sync-clock-drives`).</source>
        <translation>Step on the SYNC clock: one period per SYNC while SYNCs arrive (heartbeats, transitions and --fail times then follow the master&apos;s cycles: for `ulel session run --backend canopen --sync-clock-drives`).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="125"/>
        <source>expected: ulel drives simulate ...</source>
        <translation>expected: ulel drives simulate ...</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="126"/>
        <location filename="../app/cli/hardware_command.cpp" line="44"/>
        <source>--interface is required</source>
        <translation>--interface is required</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="133"/>
        <source>--profile: expected epos4, epos2 or three of them</source>
        <translation>--profile: expected epos4, epos2 or three of them</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="138"/>
        <source>--profile: &apos;%1&apos; is neither epos4 nor epos2</source>
        <translation>--profile: &apos;%1&apos; is neither epos4 nor epos2</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="145"/>
        <location filename="../app/cli/hardware_command.cpp" line="48"/>
        <source>--period-ms must be within 1..100</source>
        <translation>--period-ms must be within 1..100</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="157"/>
        <location filename="../app/cli/simulate_command.cpp" line="113"/>
        <source>--subject: %1</source>
        <translation>--subject: %1</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="162"/>
        <source>--spasticity must be a positive gain in N·m·s/rad</source>
        <translation>--spasticity must be a positive gain in N·m·s/rad</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="164"/>
        <source>--spasticity needs a simulated arm (--subject A, B or H,M)</source>
        <translation>--spasticity needs a simulated arm (--subject A, B or H,M)</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="172"/>
        <source>--fail: %1</source>
        <translation>--fail: %1</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="178"/>
        <source>--master-node must be within 1..127</source>
        <translation>--master-node must be within 1..127</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="181"/>
        <source>--heartbeat-ms must be within 0..65535</source>
        <translation>--heartbeat-ms must be within 0..65535</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="185"/>
        <source>--duration-s must not be negative</source>
        <translation>--duration-s must not be negative</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="198"/>
        <source>simulated drives (%6,%7,%8) on %1: nodes %2,%3,%4, plant period %5 ms
</source>
        <translation>simulated drives (%6,%7,%8) on %1: nodes %2,%3,%4, plant period %5 ms
</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="232"/>
        <source>t = %1 s: injected %2 on node %3
</source>
        <translation>t = %1 s: injected %2 on node %3
</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="243"/>
        <source> node %1: %2, %3;</source>
        <translation> node %1: %2, %3;</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="249"/>
        <source>stopped: %1 SYNC, %2 TPDO, %3 RPDO, %4 heartbeats, %5 EMCY, %6 master heartbeat timeouts;%7
</source>
        <translation>stopped: %1 SYNC, %2 TPDO, %3 RPDO, %4 heartbeats, %5 EMCY, %6 master heartbeat timeouts;%7
</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="16"/>
        <source>Reproduce the thesis&apos;s results in lockstep simulation and print each table beside the
thesis&apos;s numbers: E1 (Table 3.1, adaptive control), E2 (Table 4.1, AITSMC), E3 (§5.6, observers).</source>
        <translation>Reproduce the thesis&apos;s results in lockstep simulation and print each table beside the
thesis&apos;s numbers: E1 (Table 3.1, adaptive control), E2 (Table 4.1, AITSMC), E3 (§5.6, observers).</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="19"/>
        <source>Which experiments: thesis.</source>
        <translation>Which experiments: thesis.</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="20"/>
        <source>Print JSON (keys E2, ...) instead of tables.</source>
        <translation>Print JSON (keys E2, ...) instead of tables.</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="21"/>
        <source>Also draw PNG plots into DIR (created if missing).</source>
        <translation>Also draw PNG plots into DIR (created if missing).</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="22"/>
        <source>Run only these experiments, comma-separated (E1, E2, E3).</source>
        <translation>Run only these experiments, comma-separated (E1, E2, E3).</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="25"/>
        <source>expected exactly one suite: thesis</source>
        <translation>expected exactly one suite: thesis</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="29"/>
        <source>unknown experiment &apos;%1&apos; in --only (valid: E1, E2, E3)</source>
        <translation>unknown experiment &apos;%1&apos; in --only (valid: E1, E2, E3)</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="34"/>
        <source>cannot create plot directory &apos;%1&apos;</source>
        <translation>cannot create plot directory &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="28"/>
        <source>The therapist&apos;s station: log in, patients, protocols, sessions with live plots and the emergency stop
(F12), progress review and PDF reports. Needs a display (or QT_QPA_PLATFORM=offscreen).</source>
        <translation>The therapist&apos;s station: log in, patients, protocols, sessions with live plots and the emergency stop
(F12), progress review and PDF reports. Needs a display (or QT_QPA_PLATFORM=offscreen).</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="33"/>
        <source>Offscreen tour for documentation: in a scratch database of its own (demo clinic, accounts with
random passwords) shoot every screen as DIR/&lt;screen&gt;.png, run one session, write the PDF report.</source>
        <translation>Offscreen tour for documentation: in a scratch database of its own (demo clinic, accounts with
random passwords) shoot every screen as DIR/&lt;screen&gt;.png, run one session, write the PDF report.</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="38"/>
        <source>On a new database, add the demo clinic first (patients, the example protocols, past sessions).
Without a display, run the headless demo session instead (ulel demo).</source>
        <translation>On a new database, add the demo clinic first (patients, the example protocols, past sessions).
Without a display, run the headless demo session instead (ulel demo).</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="45"/>
        <source>no display: set DISPLAY (or WAYLAND_DISPLAY), or QT_QPA_PLATFORM=offscreen</source>
        <translation>no display: set DISPLAY (or WAYLAND_DISPLAY), or QT_QPA_PLATFORM=offscreen</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="46"/>
        <source>ulel gui: no display; running the demo session headless instead (ulel demo)</source>
        <translation>ulel gui: no display; running the demo session headless instead (ulel demo)</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="56"/>
        <source>--tour uses a scratch database of its own: leave out --db</source>
        <translation>--tour uses a scratch database of its own: leave out --db</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="83"/>
        <source>ulel gui: added the demo clinic (%1 patients, %2 protocols, %3 sessions)</source>
        <translation>ulel gui: added the demo clinic (%1 patients, %2 protocols, %3 sessions)</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="35"/>
        <source>The action (check).</source>
        <translation>The action (check).</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="38"/>
        <source>Control period for the bus-load figure, ms.</source>
        <translation>Control period for the bus-load figure, ms.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="39"/>
        <source>Bit rate, bit/s.</source>
        <translation>Bit rate, bit/s.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="40"/>
        <source>SDO timeout per transfer, ms.</source>
        <translation>SDO timeout per transfer, ms.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="43"/>
        <source>expected: ulel hardware check ...</source>
        <translation>expected: ulel hardware check ...</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="51"/>
        <source>--bitrate must be within 10000..1000000</source>
        <translation>--bitrate must be within 10000..1000000</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="54"/>
        <source>--timeout-ms must be within 1..10000</source>
        <translation>--timeout-ms must be within 1..10000</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="66"/>
        <source>node %1: not found (%2)
</source>
        <translation>node %1: not found (%2)
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="70"/>
        <source>node %1: %2
</source>
        <translation>node %1: %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="72"/>
        <source>(no 0x1008)</source>
        <translation>(no 0x1008)</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="73"/>
        <source>  device type %1 (%2)
</source>
        <translation>  device type %1 (%2)
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="75"/>
        <source>CiA 402 drive</source>
        <translation>CiA 402 drive</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="75"/>
        <source>not a CiA 402 drive</source>
        <translation>not a CiA 402 drive</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="76"/>
        <source>  identity: vendor %1, product %2, revision (firmware) %3, serial %4
</source>
        <translation>  identity: vendor %1, product %2, revision (firmware) %3, serial %4
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="78"/>
        <source>  NMT state: %1
</source>
        <translation>  NMT state: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="80"/>
        <source>unknown (heartbeat off, 0x1017 = 0)</source>
        <translation>unknown (heartbeat off, 0x1017 = 0)</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="81"/>
        <source>unknown (no heartbeat)</source>
        <translation>unknown (no heartbeat)</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="82"/>
        <source>  CiA 402 state: %1 (statusword %2)
</source>
        <translation>  CiA 402 state: %1 (statusword %2)
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="83"/>
        <location filename="../app/cli/hardware_command.cpp" line="89"/>
        <source>unknown</source>
        <translation>unknown</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="86"/>
        <source>  fault: %1 %2
</source>
        <translation>  fault: %1 %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="91"/>
        <source>  limit switches: negative %1, positive %2
</source>
        <translation>  limit switches: negative %1, positive %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="94"/>
        <source>  position: referenced
</source>
        <translation>  position: referenced
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="95"/>
        <source>  position: not referenced (incremental encoder: `ulel hardware reference --confirm-pose`)
</source>
        <translation>  position: not referenced (incremental encoder: `ulel hardware reference --confirm-pose`)
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="89"/>
        <source>pressed</source>
        <comment>switch</comment>
        <translation>pressed</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="30"/>
        <source>ulel hardware check: list the CANopen drives on a CAN interface (identity, NMT and CiA 402 state,
fault, limit switches, referencing) and the bus load of the cyclic exchange. Reads only.
ulel hardware reference --confirm-pose: reference the drives at the device&apos;s reference pose
(see `ulel hardware reference --help`).</source>
        <translation>ulel hardware check: list the CANopen drives on a CAN interface (identity, NMT and CiA 402 state,
fault, limit switches, referencing) and the bus load of the cyclic exchange. Reads only.
ulel hardware reference --confirm-pose: reference the drives at the device&apos;s reference pose
(see `ulel hardware reference --help`).</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="89"/>
        <source>released</source>
        <comment>switch</comment>
        <translation>released</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="103"/>
        <source>bus load at %1 ms, %2 bit/s: %3 % worst case (%4 bits per cycle)%5
</source>
        <translation>bus load at %1 ms, %2 bit/s: %3 % worst case (%4 bits per cycle)%5
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="109"/>
        <source>%1 of 3 drives found
</source>
        <translation>%1 of 3 drives found
</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="19"/>
        <source>Identify the base parameters chi on the simulated plant (true parameters = CAD perturbed by
--perturbation): online, the estimator of eq. 3.3; ls, friction from constant-velocity sweeps
(eqs. 2.25-2.26) and inertial parameters by bounded least squares around the CAD values.
Prints chi-hat, the relative torque error ||tau - W chi-hat|| / ||tau|| and each parameter&apos;s error.</source>
        <translation>Identify the base parameters chi on the simulated plant (true parameters = CAD perturbed by
--perturbation): online, the estimator of eq. 3.3; ls, friction from constant-velocity sweeps
(eqs. 2.25-2.26) and inertial parameters by bounded least squares around the CAD values.
Prints chi-hat, the relative torque error ||tau - W chi-hat|| / ||tau|| and each parameter&apos;s error.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="24"/>
        <source>online or ls.</source>
        <translation>online or ls.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="25"/>
        <source>Simulated arm: none, A, B or H,M.</source>
        <translation>Simulated arm: none, A, B or H,M.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="26"/>
        <source>Position noise SNR, dB; &apos;none&apos; for no noise.</source>
        <translation>Position noise SNR, dB; &apos;none&apos; for no noise.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="27"/>
        <source>Relative 1-sigma perturbation of the plant&apos;s parameters.</source>
        <translation>Relative 1-sigma perturbation of the plant&apos;s parameters.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="28"/>
        <source>Exciting run, s.</source>
        <translation>Exciting run, s.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="29"/>
        <source>Seed.</source>
        <translation>Seed.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="30"/>
        <source>Save the identified device configuration to FILE (refused if not physical).</source>
        <translation>Save the identified device configuration to FILE (refused if not physical).</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="31"/>
        <location filename="../app/cli/patient_command.cpp" line="141"/>
        <source>Print JSON.</source>
        <translation>Print JSON.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="39"/>
        <source>%1</source>
        <translation>%1</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="48"/>
        <location filename="../app/cli/session_command.cpp" line="93"/>
        <location filename="../app/cli/simulate_command.cpp" line="108"/>
        <source>--seed must not be negative</source>
        <translation>--seed must not be negative</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="54"/>
        <source>the identification cannot run: %1</source>
        <translation>the identification cannot run: %1</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="61"/>
        <source>the estimate is not a physical device configuration: %1</source>
        <translation>the estimate is not a physical device configuration: %1</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="88"/>
        <source>Identification (%1) on the simulated plant, %2 s, SNR %3

%4 %5 %6 %7
</source>
        <translation>Identification (%1) on the simulated plant, %2 s, SNR %3

%4 %5 %6 %7
</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="91"/>
        <source>%1 dB</source>
        <translation>%1 dB</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="91"/>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="92"/>
        <source>parameter</source>
        <translation>parameter</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="93"/>
        <source>estimated</source>
        <translation>estimated</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="94"/>
        <source>true</source>
        <translation>true</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="95"/>
        <source>error %</source>
        <translation>error %</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="103"/>
        <source>
relative torque error ||tau - W chi-hat|| / ||tau|| = %1 % (with the true chi: %2 %)
</source>
        <translation>
relative torque error ||tau - W chi-hat|| / ||tau|| = %1 % (with the true chi: %2 %)
</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="106"/>
        <source>the estimate is a valid device configuration (--save FILE writes it)
</source>
        <translation>the estimate is a valid device configuration (--save FILE writes it)
</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="107"/>
        <source>the estimate is not a valid device configuration: %1
</source>
        <translation>the estimate is not a valid device configuration: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="55"/>
        <source>Password for %1: </source>
        <translation>Password for %1: </translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="81"/>
        <source>Log in as this account (required once the database has accounts).</source>
        <translation>Log in as this account (required once the database has accounts).</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="82"/>
        <source>Read the password from standard input (first line).</source>
        <translation>Read the password from standard input (first line).</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="122"/>
        <source>Repeat it: </source>
        <translation>Repeat it: </translation>
    </message>
    <message>
        <location filename="../app/cli/model_command.cpp" line="16"/>
        <source>Evaluate the ULEL dynamic model tau = M(q) ddq + C(q,dq) dq + G(q) + D(dq) at one state.
Prints JSON with tau, M, C, G (SI units) and the reflected motor inertia Ia, which is
reported separately and not included in M or tau. Angles in rad.</source>
        <translation>Evaluate the ULEL dynamic model tau = M(q) ddq + C(q,dq) dq + G(q) + D(dq) at one state.
Prints JSON with tau, M, C, G (SI units) and the reflected motor inertia Ia, which is
reported separately and not included in M or tau. Angles in rad.</translation>
    </message>
    <message>
        <location filename="../app/cli/model_command.cpp" line="20"/>
        <source>Joint positions, rad: shoulder,elbow,wrist.</source>
        <translation>Joint positions, rad: shoulder,elbow,wrist.</translation>
    </message>
    <message>
        <location filename="../app/cli/model_command.cpp" line="21"/>
        <source>Joint velocities, rad/s.</source>
        <translation>Joint velocities, rad/s.</translation>
    </message>
    <message>
        <location filename="../app/cli/model_command.cpp" line="22"/>
        <source>Joint accelerations, rad/s^2.</source>
        <translation>Joint accelerations, rad/s^2.</translation>
    </message>
    <message>
        <location filename="../app/cli/model_command.cpp" line="23"/>
        <source>Device configuration file (JSON); default: built-in chi_nom and geometry.</source>
        <translation>Device configuration file (JSON); default: built-in chi_nom and geometry.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="37"/>
        <source>Archive a patient: hidden from &apos;ulel patient list&apos; (see --archived), no new session can be
started, and every recorded session stays in the reports. Nothing is deleted.</source>
        <translation>Archive a patient: hidden from &apos;ulel patient list&apos; (see --archived), no new session can be
started, and every recorded session stays in the reports. Nothing is deleted.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="39"/>
        <source>Restore an archived patient: listed again, and sessions can be run.</source>
        <translation>Restore an archived patient: listed again, and sessions can be run.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="40"/>
        <location filename="../app/cli/patient_command.cpp" line="140"/>
        <location filename="../app/cli/report_command.cpp" line="178"/>
        <location filename="../app/cli/session_command.cpp" line="32"/>
        <source>Patient identifier.</source>
        <translation>Patient identifier.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="42"/>
        <location filename="../app/cli/patient_changes_command.cpp" line="69"/>
        <source>--patient is required</source>
        <translation>--patient is required</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="53"/>
        <source>archived patient %1 (restore with &apos;ulel patient restore --patient %1&apos;)
</source>
        <translation>archived patient %1 (restore with &apos;ulel patient restore --patient %1&apos;)
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="54"/>
        <source>restored patient %1
</source>
        <translation>restored patient %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="63"/>
        <source>Edit a patient: the options given replace the stored values, the others stay. The new
values are checked as &apos;ulel patient add&apos; checks them; on any error nothing changes.
Ranges are prescribed per joint in degrees.</source>
        <translation>Edit a patient: the options given replace the stored values, the others stay. The new
values are checked as &apos;ulel patient add&apos; checks them; on any error nothing changes.
Ranges are prescribed per joint in degrees.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="66"/>
        <source>Identifier of the patient to edit.</source>
        <translation>Identifier of the patient to edit.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="71"/>
        <source>nothing to change: give at least one field option (see &apos;ulel patient edit --help&apos;)</source>
        <translation>nothing to change: give at least one field option (see &apos;ulel patient edit --help&apos;)</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="92"/>
        <source>patient %1: nothing changed
</source>
        <translation>patient %1: nothing changed
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="93"/>
        <source>edited patient %1: %2
</source>
        <translation>edited patient %1: %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="29"/>
        <source>  born          %1
</source>
        <translation>  born          %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="30"/>
        <source>  sex           %1
</source>
        <translation>  sex           %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="31"/>
        <source>  height        %1 m
</source>
        <translation>  height        %1 m
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="32"/>
        <source>  mass          %1 kg
</source>
        <translation>  mass          %1 kg
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="33"/>
        <source>  affected side %1
</source>
        <translation>  affected side %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="37"/>
        <source>  %1 range %2° to %3°
</source>
        <translation>  %1 range %2° to %3°
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="42"/>
        <source>  spasm sensitivity %1 (thresholds shoulder/elbow/wrist %2/%3/%4 N·m)
</source>
        <translation>  spasm sensitivity %1 (thresholds shoulder/elbow/wrist %2/%3/%4 N·m)
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="45"/>
        <source>  notes         %1
</source>
        <translation>  notes         %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="47"/>
        <source>  archived      since %1 (no new session; its sessions stay in the reports)
</source>
        <translation>  archived      since %1 (no new session; its sessions stay in the reports)
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="54"/>
        <source>Add a patient. Ranges are prescribed per joint in degrees.</source>
        <translation>Add a patient. Ranges are prescribed per joint in degrees.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="60"/>
        <location filename="../app/cli/patient_command.cpp" line="144"/>
        <location filename="../app/cli/protocol_command.cpp" line="180"/>
        <location filename="../app/cli/protocol_command.cpp" line="192"/>
        <source>--id is required</source>
        <translation>--id is required</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="61"/>
        <source>--name is required</source>
        <translation>--name is required</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="73"/>
        <source>added patient %1
</source>
        <translation>added patient %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="96"/>
        <source>%1  %2  last session %3, %4 completed, RTE%5%6
</source>
        <translation>%1  %2  last session %3, %4 completed, RTE%5%6
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="99"/>
        <source>never</source>
        <comment>no session yet</comment>
        <translation>never</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="101"/>
        <source>  (archived)</source>
        <translation>  (archived)</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="106"/>
        <source>List the patients (archived ones only with --archived or --all): identifier, name, the date of the last
session, the sessions completed, and per joint the trend of the RTE over the last two completed
sessions: ↓ lower (the arm followed the prescribed motion more closely), ↑ higher, → within 5 %,
– not known.</source>
        <translation>List the patients (archived ones only with --archived or --all): identifier, name, the date of the last
session, the sessions completed, and per joint the trend of the RTE over the last two completed
sessions: ↓ lower (the arm followed the prescribed motion more closely), ↑ higher, → within 5 %,
– not known.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="114"/>
        <source>Print JSON: a list of patient records (&quot;id&quot;, ...) with &quot;archived&quot;, &quot;last_session_at&quot;, &quot;sessions_completed&quot; and &quot;rte_trend&quot; (per joint: &quot;last_percent&quot;, &quot;previous_percent&quot;, &quot;trend&quot;: down, steady, up or unknown).</source>
        <translation>Print JSON: a list of patient records (&quot;id&quot;, ...) with &quot;archived&quot;, &quot;last_session_at&quot;, &quot;sessions_completed&quot; and &quot;rte_trend&quot; (per joint: &quot;last_percent&quot;, &quot;previous_percent&quot;, &quot;trend&quot;: down, steady, up or unknown).</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="117"/>
        <source>List the archived patients only.</source>
        <translation>List the archived patients only.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="118"/>
        <source>List active and archived patients.</source>
        <translation>List active and archived patients.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="122"/>
        <source>--archived and --all exclude each other</source>
        <translation>--archived and --all exclude each other</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="130"/>
        <source>no archived patients
</source>
        <translation>no archived patients
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="130"/>
        <source>no patients
</source>
        <translation>no patients
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="137"/>
        <source>Show one patient.</source>
        <translation>Show one patient.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="162"/>
        <source>usage: ulel patient add|edit|archive|restore|list|show [options] (see &apos;ulel patient add --help&apos;)</source>
        <translation>usage: ulel patient add|edit|archive|restore|list|show [options] (see &apos;ulel patient add --help&apos;)</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="21"/>
        <source>--%1 expects one of %2, got &apos;%3&apos;</source>
        <translation>--%1 expects one of %2, got &apos;%3&apos;</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="39"/>
        <source>unique without regard to case, e.g. hospital number; 1 to 64 characters, trimmed, no control or invisible characters</source>
        <translation>unique without regard to case, e.g. hospital number; 1 to 64 characters, trimmed, no control or invisible characters</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="43"/>
        <source>Patient identifier (%1).</source>
        <translation>Patient identifier (%1).</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="43"/>
        <source>New patient identifier (%1).</source>
        <translation>New patient identifier (%1).</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="45"/>
        <source>Full name.</source>
        <translation>Full name.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="46"/>
        <source>Height, m: (0, 3]. The simulator models 1.0 to 2.5 m.</source>
        <translation>Height, m: (0, 3]. The simulator models 1.0 to 2.5 m.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="47"/>
        <source>Body mass, kg: (0, 500]. The simulator models 20 to 250 kg.</source>
        <translation>Body mass, kg: (0, 500]. The simulator models 20 to 250 kg.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="48"/>
        <source>Birth date, YYYY-MM-DD, from 1900-01-01 to today.</source>
        <translation>Birth date, YYYY-MM-DD, from 1900-01-01 to today.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="53"/>
        <source> Default: %1.</source>
        <translation> Default: %1.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="57"/>
        <source>female, male, other or unspecified.</source>
        <translation>female, male, other or unspecified.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="59"/>
        <source>Affected side: left, right, both or none.</source>
        <translation>Affected side: left, right, both or none.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="62"/>
        <source>Prescribed %1 range, degrees: MIN,MAX.</source>
        <translation>Prescribed %1 range, degrees: MIN,MAX.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="63"/>
        <source>Free-text notes.</source>
        <translation>Free-text notes.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="66"/>
        <source>How readily a session reacts to a spasm: low, medium or high (thresholds in SAFETY.md).</source>
        <translation>How readily a session reacts to a spasm: low, medium or high (thresholds in SAFETY.md).</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="95"/>
        <source>--%1 expects MIN,MAX in degrees</source>
        <translation>--%1 expects MIN,MAX in degrees</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="103"/>
        <source>--spasm-sensitivity must be low, medium or high, not &apos;%1&apos;</source>
        <translation>--spasm-sensitivity must be low, medium or high, not &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="48"/>
        <source>  %1, %2 repetition(s) x %3 set(s), rest %4 s, controller %5, observer %6
</source>
        <translation>  %1, %2 repetition(s) x %3 set(s), rest %4 s, controller %5, observer %6
</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="49"/>
        <source>sequential</source>
        <translation>sequential</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="49"/>
        <source>simultaneous</source>
        <translation>simultaneous</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="55"/>
        <source>  %1 %2° to %3°, %4
</source>
        <translation>  %1 %2° to %3°, %4
</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="59"/>
        <source>period %1 s</source>
        <translation>period %1 s</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="60"/>
        <source>peak speed %1°/s</source>
        <translation>peak speed %1°/s</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="76"/>
        <source>Prescribe a passive flexion/extension protocol. Angles in degrees.</source>
        <translation>Prescribe a passive flexion/extension protocol. Angles in degrees.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="77"/>
        <source>Protocol identifier (unique).</source>
        <translation>Protocol identifier (unique).</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="78"/>
        <source>Title.</source>
        <translation>Title.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="80"/>
        <source>A moving joint, repeatable: NAME:MIN_DEG:MAX_DEG:PERIOD_S (NAME shoulder, elbow or wrist).</source>
        <translation>A moving joint, repeatable: NAME:MIN_DEG:MAX_DEG:PERIOD_S (NAME shoulder, elbow or wrist).</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="82"/>
        <source>sequential (one joint at a time, in the --joint order) or simultaneous.</source>
        <translation>sequential (one joint at a time, in the --joint order) or simultaneous.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="84"/>
        <source>Cycles per joint per set.</source>
        <translation>Cycles per joint per set.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="85"/>
        <source>Sets.</source>
        <translation>Sets.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="86"/>
        <source>Rest between sets, s.</source>
        <translation>Rest between sets, s.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="87"/>
        <source>Start at this fraction of the range and widen over 3 cycles.</source>
        <translation>Start at this fraction of the range and widen over 3 cycles.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="89"/>
        <source>Controller: %1.</source>
        <translation>Controller: %1.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="93"/>
        <source>Observer: %1 (none: the device&apos;s default).</source>
        <translation>Observer: %1 (none: the device&apos;s default).</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="96"/>
        <source>Pose to rest in before and after, degrees: shoulder,elbow,wrist.</source>
        <translation>Pose to rest in before and after, degrees: shoulder,elbow,wrist.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="97"/>
        <source>Free text.</source>
        <translation>Free text.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="100"/>
        <source>--id and --name are required</source>
        <translation>--id and --name are required</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="102"/>
        <source>at least one --joint NAME:MIN_DEG:MAX_DEG:PERIOD_S is required</source>
        <translation>at least one --joint NAME:MIN_DEG:MAX_DEG:PERIOD_S is required</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="111"/>
        <source>--order expects sequential or simultaneous</source>
        <translation>--order expects sequential or simultaneous</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="115"/>
        <source>--joint expects NAME:MIN_DEG:MAX_DEG:PERIOD_S, got &apos;%1&apos;</source>
        <translation>--joint expects NAME:MIN_DEG:MAX_DEG:PERIOD_S, got &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="119"/>
        <source>--joint: unknown joint &apos;%1&apos; (shoulder, elbow or wrist)</source>
        <translation>--joint: unknown joint &apos;%1&apos; (shoulder, elbow or wrist)</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="125"/>
        <source>--joint: %1 given twice</source>
        <translation>--joint: %1 given twice</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="137"/>
        <source>added protocol %1
</source>
        <translation>added protocol %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="143"/>
        <source>Import a protocol file (JSON, format ulel-protocol version 1; see protocols/README.md).</source>
        <translation>Import a protocol file (JSON, format ulel-protocol version 1; see protocols/README.md).</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="144"/>
        <source>The protocol file.</source>
        <translation>The protocol file.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="147"/>
        <source>expected exactly one protocol file</source>
        <translation>expected exactly one protocol file</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="154"/>
        <source>imported protocol %1
</source>
        <translation>imported protocol %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="159"/>
        <source>List the stored protocols.</source>
        <translation>List the stored protocols.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="160"/>
        <source>Print JSON: a list of objects with &quot;id&quot;, &quot;name&quot;, &quot;created_at&quot;.</source>
        <translation>Print JSON: a list of objects with &quot;id&quot;, &quot;name&quot;, &quot;created_at&quot;.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="164"/>
        <source>no protocols
</source>
        <translation>no protocols
</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="178"/>
        <source>Show one protocol.</source>
        <translation>Show one protocol.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="179"/>
        <location filename="../app/cli/protocol_command.cpp" line="190"/>
        <location filename="../app/cli/session_command.cpp" line="33"/>
        <source>Protocol identifier.</source>
        <translation>Protocol identifier.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="189"/>
        <source>Export a protocol as a JSON file (to --out, or to standard output).</source>
        <translation>Export a protocol as a JSON file (to --out, or to standard output).</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="191"/>
        <source>Write to this file instead of standard output.</source>
        <translation>Write to this file instead of standard output.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="214"/>
        <source>usage: ulel protocol add|list|show|export|import [options]</source>
        <translation>usage: ulel protocol add|list|show|export|import [options]</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/cli/report_command.cpp" line="106"/>
        <source>Progress report — %1 (%2), %n session(s)
</source>
        <translation>
            <numerusform>Progress report — %1 (%2), %n session
</numerusform>
            <numerusform>Progress report — %1 (%2), %n sessions
</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="109"/>
        <source>
session %1  %2  %3  %4 s  %5  (%6 samples)  run by %7
</source>
        <translation>
session %1  %2  %3  %4 s  %5  (%6 samples)  run by %7
</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="119"/>
        <location filename="../app/cli/session_run.cpp" line="48"/>
        <source>joint</source>
        <translation>joint</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="136"/>
        <source>  %1 k, b withheld: %2
</source>
        <translation>  %1 k, b withheld: %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="145"/>
        <source>  note by %1: %2
</source>
        <translation>  note by %1: %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="150"/>
        <source>
Trend across sessions (least-squares slope per session; first → last):
</source>
        <translation>
Trend across sessions (least-squares slope per session; first → last):
</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="155"/>
        <source>%1 %2 → %3 (slope %4)</source>
        <translation>%1 %2 → %3 (slope %4)</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="172"/>
        <source>A patient&apos;s progress: per session the date, protocol, duration, status, RTE and MCV, interaction-torque
peak and RMS, passive stiffness and viscosity per joint, its safety events (trips, spasms, alarms) in the
reader&apos;s language; and the trend across sessions.</source>
        <translation>A patient&apos;s progress: per session the date, protocol, duration, status, RTE and MCV, interaction-torque
peak and RMS, passive stiffness and viscosity per joint, its safety events (trips, spasms, alarms) in the
reader&apos;s language; and the trend across sessions.</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="179"/>
        <source>Print JSON: {&quot;patient&quot;: {...}, &quot;sessions&quot;: [...], &quot;trend&quot;: {...}}.</source>
        <translation>Print JSON: {&quot;patient&quot;: {...}, &quot;sessions&quot;: [...], &quot;trend&quot;: {...}}.</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="180"/>
        <source>Write the PDF report (the GUI&apos;s export) to FILE instead of printing.</source>
        <translation>Write the PDF report (the GUI&apos;s export) to FILE instead of printing.</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="184"/>
        <location filename="../app/cli/therapist_command.cpp" line="22"/>
        <source>--%1 is required</source>
        <translation>--%1 is required</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="26"/>
        <source>Run one therapy session for a patient with a stored protocol on the simulated robot (or the real one:
--backend canopen), and record it.
Lockstep by default (as fast as the CPU allows, deterministic); --realtime paces it at 1 kHz wall clock.</source>
        <translation>Run one therapy session for a patient with a stored protocol on the simulated robot (or the real one:
--backend canopen), and record it.
Lockstep by default (as fast as the CPU allows, deterministic); --realtime paces it at 1 kHz wall clock.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="37"/>
        <source>Robot backend: %1 (simulated robot) or %2 (the real robot over CAN).</source>
        <translation>Robot backend: %1 (simulated robot) or %2 (the real robot over CAN).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="41"/>
        <source>Simulated arm: none, A, B or H,M (default: the patient&apos;s height and mass).</source>
        <translation>Simulated arm: none, A, B or H,M (default: the patient&apos;s height and mass).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="42"/>
        <source>Spastic stretch-reflex gain of the simulated arm, N·m·s/rad (above 0.3 rad/s).</source>
        <translation>Spastic stretch-reflex gain of the simulated arm, N·m·s/rad (above 0.3 rad/s).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="45"/>
        <source>Where the simulated arm starts, degrees (default: the protocol&apos;s rest pose).</source>
        <translation>Where the simulated arm starts, degrees (default: the protocol&apos;s rest pose).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="46"/>
        <source>Wall-clock 1 kHz (SCHED_FIFO and mlockall where permitted).</source>
        <translation>Wall-clock 1 kHz (SCHED_FIFO and mlockall where permitted).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="47"/>
        <source>Store every 1 kHz sample (default: every 10th, 100 Hz).</source>
        <translation>Store every 1 kHz sample (default: every 10th, 100 Hz).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="50"/>
        <source>Store samples as float64, bit-exact (default float32: ~1e-7 relative, finer than the encoders).</source>
        <translation>Store samples as float64, bit-exact (default float32: ~1e-7 relative, finer than the encoders).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="51"/>
        <source>Seed of the simulated plant.</source>
        <translation>Seed of the simulated plant.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="54"/>
        <source>Simulate a spasm (repeatable, up to 8): AT_S:JOINT:TORQUE_NM[:DURATION_S], JOINT shoulder, elbow or wrist, duration 1 s by default; the torque opposes the joint&apos;s motion at onset.</source>
        <translation>Simulate a spasm (repeatable, up to 8): AT_S:JOINT:TORQUE_NM[:DURATION_S], JOINT shoulder, elbow or wrist, duration 1 s by default; the torque opposes the joint&apos;s motion at onset.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="58"/>
        <source>Print the session&apos;s results as JSON.</source>
        <translation>Print the session&apos;s results as JSON.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="62"/>
        <source>--patient and --protocol are required</source>
        <translation>--patient and --protocol are required</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="65"/>
        <source>unknown backend &apos;%1&apos; (valid: %2)</source>
        <translation>unknown backend &apos;%1&apos; (valid: %2)</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="89"/>
        <source>--spasm: %1</source>
        <translation>--spasm: %1</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="112"/>
        <source>Write the therapist&apos;s note on an ended session; the progress report prints it with the session.
Writing again replaces the note shown; every version is kept (and audited).</source>
        <translation>Write the therapist&apos;s note on an ended session; the progress report prints it with the session.
Writing again replaces the note shown; every version is kept (and audited).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="116"/>
        <source>Session id (as &apos;ulel report&apos; lists it).</source>
        <translation>Session id (as &apos;ulel report&apos; lists it).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="117"/>
        <source>The note (up to 4000 characters; \n for a line break).</source>
        <translation>The note (up to 4000 characters; \n for a line break).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="121"/>
        <source>--session and --text are required</source>
        <translation>--session and --text are required</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="137"/>
        <source>session %1: note %2 written
</source>
        <translation>session %1: note %2 written
</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="145"/>
        <source>usage: ulel session run|note [options] (see &apos;ulel session run --help&apos;)</source>
        <translation>usage: ulel session run|note [options] (see &apos;ulel session run --help&apos;)</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="41"/>
        <source>session %1: %2 after %3 s (%4 samples produced, %5 stored)
</source>
        <translation>session %1: %2 after %3 s (%4 samples produced, %5 stored)
</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="67"/>
        <source>%1 passive resistance withheld: %2
</source>
        <translation>%1 passive resistance withheld: %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="70"/>
        <source>timing: %1 cycles, %2 overruns, wake-up latency p50/p99/p99.9/max %3/%4/%5/%6 µs, compute p50/max %7/%8 µs%9
</source>
        <translation>timing: %1 cycles, %2 overruns, wake-up latency p50/p99/p99.9/max %3/%4/%5/%6 µs, compute p50/max %7/%8 µs%9
</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="81"/>
        <source>, %1 telemetry samples dropped</source>
        <translation>, %1 telemetry samples dropped</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="82"/>
        <source>events: %1 dropped (the event ring was full)
</source>
        <translation>events: %1 dropped (the event ring was full)
</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="103"/>
        <source>note: the protocol names no observer; the device default &apos;%1&apos; estimates τh
</source>
        <translation>note: the protocol names no observer; the device default &apos;%1&apos; estimates τh
</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="28"/>
        <source>RTE (%)</source>
        <translation>RTE (%)</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="29"/>
        <source>MCV (N·m)</source>
        <translation>MCV (N·m)</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="30"/>
        <source>max |e| (°)</source>
        <translation>max |e| (°)</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="31"/>
        <source>RMS e (°)</source>
        <translation>RMS e (°)</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="41"/>
        <source>
interaction-torque estimate vs the plant&apos;s true tau_h (N·m): RMS error / peak error
</source>
        <translation>
interaction-torque estimate vs the plant&apos;s true tau_h (N·m): RMS error / peak error
</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="55"/>
        <source>Run the simulated exoskeleton-plus-arm plant closed-loop in lockstep (1 ms control period,
deterministic) and print per-joint tracking figures: RTE and MCV as thesis Table 4.1 defines
them, over the metrics window.</source>
        <translation>Run the simulated exoskeleton-plus-arm plant closed-loop in lockstep (1 ms control period,
deterministic) and print per-joint tracking figures: RTE and MCV as thesis Table 4.1 defines
them, over the metrics window.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="59"/>
        <source>Simulated duration, s.</source>
        <translation>Simulated duration, s.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="61"/>
        <source>Reference: thesis-4.29 (eq. 4.29, from q(0) = [0, 90°, 0]).</source>
        <translation>Reference: thesis-4.29 (eq. 4.29, from q(0) = [0, 90°, 0]).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="66"/>
        <source>Controller:%1</source>
        <translation>Controller:%1</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="69"/>
        <source>Simulated arm: none, A (1.71 m, 74 kg), B (1.69 m, 70 kg) or H,M (m, kg).</source>
        <translation>Simulated arm: none, A (1.71 m, 74 kg), B (1.69 m, 70 kg) or H,M (m, kg).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="70"/>
        <source>Random seed of the plant (noise, parameter perturbation).</source>
        <translation>Random seed of the plant (noise, parameter perturbation).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="72"/>
        <source>Additive white noise on the measured positions at this SNR, dB (default: none).</source>
        <translation>Additive white noise on the measured positions at this SNR, dB (default: none).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="74"/>
        <source>Relative 1-sigma perturbation of the plant&apos;s true parameters.</source>
        <translation>Relative 1-sigma perturbation of the plant&apos;s true parameters.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="75"/>
        <source>Start of the metrics window, s.</source>
        <translation>Start of the metrics window, s.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="76"/>
        <source>End of the metrics window, s (default: the end).</source>
        <translation>End of the metrics window, s (default: the end).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="81"/>
        <source>Interaction-torque observer:%1</source>
        <translation>Interaction-torque observer:%1</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="83"/>
        <source>External torque on the joints: thesis-5.18 (eq. 5.18, from t = 5 s) or none.</source>
        <translation>External torque on the joints: thesis-5.18 (eq. 5.18, from t = 5 s) or none.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="85"/>
        <source>Feed the observer&apos;s velocity estimate to the controller.</source>
        <translation>Feed the observer&apos;s velocity estimate to the controller.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="87"/>
        <source>No command delay and no current-loop lag: the plant applies exactly the command (an
idealisation, to show what the real actuator costs the observers).</source>
        <translation>No command delay and no current-loop lag: the plant applies exactly the command (an
idealisation, to show what the real actuator costs the observers).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="90"/>
        <source>Print JSON instead of a table.</source>
        <translation>Print JSON instead of a table.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="103"/>
        <source>--duration must be in (0, 86400] s</source>
        <translation>--duration must be in (0, 86400] s</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="105"/>
        <source>unknown trajectory &apos;%1&apos; (valid: thesis-4.29)</source>
        <translation>unknown trajectory &apos;%1&apos; (valid: thesis-4.29)</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="118"/>
        <source>--perturbation must be in [0, 0.5]</source>
        <translation>--perturbation must be in [0, 0.5]</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="127"/>
        <source>unknown external torque &apos;%1&apos; (valid: thesis-5.18, none)</source>
        <translation>unknown external torque &apos;%1&apos; (valid: thesis-5.18, none)</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="135"/>
        <source>the metrics window must satisfy 0 &lt;= --metrics-from &lt; --metrics-to and start before the end</source>
        <translation>the metrics window must satisfy 0 &lt;= --metrics-from &lt; --metrics-to and start before the end</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="155"/>
        <source>--observer-velocity needs an --observer</source>
        <translation>--observer-velocity needs an --observer</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="184"/>
        <source>Simulated %1 s of %2 with controller %3, subject %4; metrics over %5–%6 s.</source>
        <translation>Simulated %1 s of %2 with controller %3, subject %4; metrics over %5–%6 s.</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="49"/>
        <source>system (no login)</source>
        <translation>system (no login)</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="50"/>
        <source>disabled</source>
        <comment>account status</comment>
        <translation>disabled</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="51"/>
        <source>locked until %1</source>
        <translation>locked until %1</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="52"/>
        <source>active</source>
        <comment>account status</comment>
        <translation>active</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="58"/>
        <source>Create an account. The first account of a database must be an admin and needs no login;
afterwards only an admin (--user) creates accounts. The new password (at least 10 characters,
not the username) is asked twice on the terminal, or read from the next line of standard input
with --password-stdin (after the admin&apos;s own password), or from ULEL_NEW_PASSWORD.</source>
        <translation>Create an account. The first account of a database must be an admin and needs no login;
afterwards only an admin (--user) creates accounts. The new password (at least 10 characters,
not the username) is asked twice on the terminal, or read from the next line of standard input
with --password-stdin (after the admin&apos;s own password), or from ULEL_NEW_PASSWORD.</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="62"/>
        <source>Login name: 1..64 of a-z 0-9 . _ -</source>
        <translation>Login name: 1..64 of a-z 0-9 . _ -</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="63"/>
        <source>Display name (default: the username).</source>
        <translation>Display name (default: the username).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="64"/>
        <source>therapist or admin.</source>
        <translation>therapist or admin.</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="69"/>
        <source>--role expects therapist or admin, got &apos;%1&apos;</source>
        <translation>--role expects therapist or admin, got &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="75"/>
        <location filename="../app/cli/therapist_command.cpp" line="139"/>
        <source>New password for %1: </source>
        <translation>New password for %1: </translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="77"/>
        <source>added admin %1
</source>
        <translation>added admin %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="77"/>
        <source>added therapist %1
</source>
        <translation>added therapist %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="84"/>
        <source>List the accounts (admins only).</source>
        <translation>List the accounts (admins only).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="85"/>
        <source>Print JSON: a list of objects with &quot;username&quot;, &quot;role&quot;, &quot;status&quot;, ...</source>
        <translation>Print JSON: a list of objects with &quot;username&quot;, &quot;role&quot;, &quot;status&quot;, ...</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="90"/>
        <source>no accounts
</source>
        <translation>no accounts
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="114"/>
        <source>Re-enable an account and clear its lock (admins only).</source>
        <translation>Re-enable an account and clear its lock (admins only).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="115"/>
        <source>Disable an account (admins only).</source>
        <translation>Disable an account (admins only).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="116"/>
        <source>The account.</source>
        <translation>The account.</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="122"/>
        <source>enabled %1
</source>
        <translation>enabled %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="122"/>
        <source>disabled %1
</source>
        <translation>disabled %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="129"/>
        <source>Change your own password, or (admins) set another account&apos;s with --username. The new password
is read like for &apos;therapist add&apos;.</source>
        <translation>Change your own password, or (admins) set another account&apos;s with --username. The new password
is read like for &apos;therapist add&apos;.</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="131"/>
        <source>The account (default: --user).</source>
        <translation>The account (default: --user).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="135"/>
        <source>this database has no accounts yet</source>
        <translation>this database has no accounts yet</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="141"/>
        <source>password of %1 changed
</source>
        <translation>password of %1 changed
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="148"/>
        <source>Show or (admins) set the lockout rule: lock an account after N wrong passwords for M minutes.</source>
        <translation>Show or (admins) set the lockout rule: lock an account after N wrong passwords for M minutes.</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="149"/>
        <source>Wrong passwords in a row that lock the account (1..100).</source>
        <translation>Wrong passwords in a row that lock the account (1..100).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="150"/>
        <source>How long the lock lasts (1..1440).</source>
        <translation>How long the lock lasts (1..1440).</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/cli/therapist_command.cpp" line="163"/>
        <source>lock after %n wrong passwords for %1 min
</source>
        <translation>
            <numerusform>lock after %n wrong password for %1 min
</numerusform>
            <numerusform>lock after %n wrong passwords for %1 min
</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="172"/>
        <source>usage: ulel therapist add|list|disable|enable|passwd|policy [options]</source>
        <translation>usage: ulel therapist add|list|disable|enable|passwd|policy [options]</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="100"/>
        <source>the real robot runs at the wall clock: a lockstep session over CAN needs drives that step per SYNC (`ulel drives simulate --sync-clock`)</source>
        <translation>the real robot runs at the wall clock: a lockstep session over CAN needs drives that step per SYNC (`ulel drives simulate --sync-clock`)</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="20"/>
        <source>no clinic set: reports are headed &quot;ULEL therapy station&quot; (an admin sets it with &apos;ulel clinic set --name NAME&apos;)
</source>
        <translation>no clinic set: reports are headed &quot;ULEL therapy station&quot; (an admin sets it with &apos;ulel clinic set --name NAME&apos;)
</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="24"/>
        <source>clinic: %1
</source>
        <translation>clinic: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="25"/>
        <source>contact: %1
</source>
        <translation>contact: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="30"/>
        <source>Show the clinic&apos;s name and contact line, as the reports&apos; header shows them.</source>
        <translation>Show the clinic&apos;s name and contact line, as the reports&apos; header shows them.</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="40"/>
        <source>Set (admins) the clinic&apos;s name and contact line (address, phone) that head every progress report.
An option left out keeps its stored value; --contact &quot;&quot; removes the contact line.</source>
        <translation>Set (admins) the clinic&apos;s name and contact line (address, phone) that head every progress report.
An option left out keeps its stored value; --contact &quot;&quot; removes the contact line.</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="42"/>
        <source>The clinic&apos;s name (one line, 1 to 120 characters).</source>
        <translation>The clinic&apos;s name (one line, 1 to 120 characters).</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="43"/>
        <source>Address and phone (one line, up to 200 characters).</source>
        <translation>Address and phone (one line, up to 200 characters).</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="46"/>
        <source>--name or --contact is required</source>
        <translation>--name or --contact is required</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="66"/>
        <source>usage: ulel clinic show|set [options]</source>
        <translation>usage: ulel clinic show|set [options]</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="12"/>
        <source>--backend canopen: the CAN interface (default: the device file&apos;s, else can0).</source>
        <translation>--backend canopen: the CAN interface (default: the device file&apos;s, else can0).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="13"/>
        <source>--backend canopen: device configuration file (JSON) with its &quot;can&quot; object.</source>
        <translation>--backend canopen: device configuration file (JSON) with its &quot;can&quot; object.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="16"/>
        <source>--backend canopen: control period, 1, 2, 5 or 10 ms (default: the device file&apos;s, else 1).</source>
        <translation>--backend canopen: control period, 1, 2, 5 or 10 ms (default: the device file&apos;s, else 1).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="20"/>
        <source>--backend canopen: the exoskeleton is at the device&apos;s reference pose (can.joints[].reference_rad); reference the drives there before the session (needed once after the drives power up).</source>
        <translation>--backend canopen: the exoskeleton is at the device&apos;s reference pose (can.joints[].reference_rad); reference the drives there before the session (needed once after the drives power up).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="24"/>
        <source>--backend canopen: the drives are `ulel drives simulate --sync-clock`; run in lockstep with them.</source>
        <translation>--backend canopen: the drives are `ulel drives simulate --sync-clock`; run in lockstep with them.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="31"/>
        <source>--%1 is an option of the simulated arm, not of --backend canopen</source>
        <translation>--%1 is an option of the simulated arm, not of --backend canopen</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="35"/>
        <source>--config and --device-config: give one device configuration</source>
        <translation>--config and --device-config: give one device configuration</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="22"/>
        <source>ulel hardware reference --interface IF --confirm-pose: reference the drives&apos; incremental encoders.
Place the exoskeleton at the device&apos;s reference pose first (the device file&apos;s
can.joints[].reference_rad); the drives then home on the current position (CiA 402 method 37),
nothing moves, and they stay referenced until they power off or reset. Sessions over CAN refuse
unreferenced drives.</source>
        <translation>ulel hardware reference --interface IF --confirm-pose: reference the drives&apos; incremental encoders.
Place the exoskeleton at the device&apos;s reference pose first (the device file&apos;s
can.joints[].reference_rad); the drives then home on the current position (CiA 402 method 37),
nothing moves, and they stay referenced until they power off or reset. Sessions over CAN refuse
unreferenced drives.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="28"/>
        <source>CAN interface (default: the device file&apos;s, else can0).</source>
        <translation>CAN interface (default: the device file&apos;s, else can0).</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="29"/>
        <source>Device configuration file (JSON) with its &quot;can&quot; object.</source>
        <translation>Device configuration file (JSON) with its &quot;can&quot; object.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="30"/>
        <source>Confirm that the exoskeleton is at the device&apos;s reference pose.</source>
        <translation>Confirm that the exoskeleton is at the device&apos;s reference pose.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="34"/>
        <source>expected: ulel hardware reference --confirm-pose ...</source>
        <translation>expected: ulel hardware reference --confirm-pose ...</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="36"/>
        <source>--confirm-pose is required: place the exoskeleton at the device&apos;s reference pose, then confirm it with --confirm-pose</source>
        <translation>--confirm-pose is required: place the exoskeleton at the device&apos;s reference pose, then confirm it with --confirm-pose</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="50"/>
        <source>--interface must name a CAN interface</source>
        <translation>--interface must name a CAN interface</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="56"/>
        <source>node %1 (%2): %3 at %4°
</source>
        <translation>node %1 (%2): %3 at %4°
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="59"/>
        <source>referenced</source>
        <translation>referenced</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="59"/>
        <source>not referenced</source>
        <translation>not referenced</translation>
    </message>
</context>
<context>
    <name>ulel::enum</name>
    <message>
        <location filename="../app/text/enum_text.cpp" line="26"/>
        <source>AITSMC</source>
        <translation>AITSMC</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="27"/>
        <source>adaptive integral terminal sliding-mode control (thesis ch. 4)</source>
        <translation>adaptive integral terminal sliding-mode control (thesis ch. 4)</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="28"/>
        <source>Adaptive</source>
        <translation>Adaptive</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="29"/>
        <source>adaptive control with the online parameter estimator (ch. 3)</source>
        <translation>adaptive control with the online parameter estimator (ch. 3)</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="30"/>
        <source>Adaptive, no estimator</source>
        <translation>Adaptive, no estimator</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="31"/>
        <source>adaptive control without the estimator (ch. 3)</source>
        <translation>adaptive control without the estimator (ch. 3)</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="32"/>
        <source>PD</source>
        <translation>PD</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="32"/>
        <source>PD with gravity compensation</source>
        <translation>PD with gravity compensation</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="36"/>
        <source>Sliding-mode momentum</source>
        <translation>Sliding-mode momentum</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="37"/>
        <source>third-order sliding-mode observer on the generalized momentum</source>
        <translation>third-order sliding-mode observer on the generalized momentum</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="38"/>
        <source>EKF + sliding-mode momentum</source>
        <translation>EKF + sliding-mode momentum</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="39"/>
        <source>sliding-mode momentum observer on a positions-only EKF&apos;s velocity</source>
        <translation>sliding-mode momentum observer on a positions-only EKF&apos;s velocity</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="40"/>
        <source>SMO (thesis)</source>
        <translation>SMO (thesis)</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="41"/>
        <source>the thesis&apos;s sliding-mode observer (ch. 5)</source>
        <translation>the thesis&apos;s sliding-mode observer (ch. 5)</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="42"/>
        <source>EKF</source>
        <translation>EKF</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="42"/>
        <source>extended Kalman filter</source>
        <translation>extended Kalman filter</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="43"/>
        <source>Momentum</source>
        <translation>Momentum</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="44"/>
        <source>generalized-momentum observer</source>
        <translation>generalized-momentum observer</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="45"/>
        <source>No observer</source>
        <translation>No observer</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="45"/>
        <source>no observer</source>
        <translation>no observer</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="60"/>
        <source>running</source>
        <translation>running</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="62"/>
        <location filename="../app/text/enum_text.cpp" line="88"/>
        <source>completed</source>
        <translation>completed</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="64"/>
        <location filename="../app/text/enum_text.cpp" line="92"/>
        <source>stopped</source>
        <translation>stopped</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="66"/>
        <location filename="../app/text/enum_text.cpp" line="94"/>
        <source>faulted</source>
        <translation>faulted</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="68"/>
        <source>interrupted</source>
        <translation>interrupted</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="76"/>
        <source>idle</source>
        <translation>idle</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="78"/>
        <source>pre-checks</source>
        <translation>pre-checks</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="80"/>
        <source>ramp-in</source>
        <translation>ramp-in</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="82"/>
        <source>exercise</source>
        <translation>exercise</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="84"/>
        <source>paused</source>
        <translation>paused</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="86"/>
        <source>ramp-out</source>
        <translation>ramp-out</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="90"/>
        <source>stopping</source>
        <translation>stopping</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="102"/>
        <source>female</source>
        <translation>female</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="104"/>
        <source>male</source>
        <translation>male</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="106"/>
        <source>other</source>
        <translation>other</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="108"/>
        <source>not specified</source>
        <translation>not specified</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="116"/>
        <source>left</source>
        <translation>left</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="118"/>
        <source>right</source>
        <translation>right</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="120"/>
        <source>both</source>
        <translation>both</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="122"/>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="130"/>
        <source>low</source>
        <translation>low</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="132"/>
        <source>medium</source>
        <translation>medium</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="134"/>
        <source>high</source>
        <translation>high</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="142"/>
        <source>therapist</source>
        <translation>therapist</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="144"/>
        <source>administrator</source>
        <translation>administrator</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="152"/>
        <source>edited</source>
        <translation>edited</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="154"/>
        <source>inserted</source>
        <translation>inserted</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="156"/>
        <source>missing</source>
        <translation>missing</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="158"/>
        <source>tail</source>
        <translation>tail</translation>
    </message>
</context>
<context>
    <name>ulel::event</name>
    <message>
        <location filename="../app/text/event_text.cpp" line="30"/>
        <source>idle</source>
        <translation>idle</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="31"/>
        <source>pre-checks</source>
        <translation>pre-checks</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="32"/>
        <source>ramp-in</source>
        <translation>ramp-in</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="33"/>
        <source>exercise</source>
        <translation>exercise</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="34"/>
        <source>paused</source>
        <translation>paused</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="35"/>
        <source>ramp-out</source>
        <translation>ramp-out</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="36"/>
        <source>completed</source>
        <translation>completed</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="37"/>
        <source>stopping</source>
        <translation>stopping</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="38"/>
        <source>stopped</source>
        <translation>stopped</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="39"/>
        <source>faulted</source>
        <translation>faulted</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="42"/>
        <source>start</source>
        <translation>start</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="43"/>
        <source>pause</source>
        <translation>pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="44"/>
        <source>resume</source>
        <translation>resume</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="45"/>
        <source>stop</source>
        <translation>stop</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="46"/>
        <source>emergency stop</source>
        <translation>emergency stop</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="49"/>
        <source>the session has not started yet</source>
        <translation>the session has not started yet</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="50"/>
        <source>the session has already started</source>
        <translation>the session has already started</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="51"/>
        <source>the session is not paused</source>
        <translation>the session is not paused</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="52"/>
        <source>the session is already paused</source>
        <translation>the session is already paused</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="53"/>
        <source>the arm is not moving yet</source>
        <translation>the arm is not moving yet</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="54"/>
        <source>the session is already stopping</source>
        <translation>the session is already stopping</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="55"/>
        <source>the session has ended</source>
        <translation>the session has ended</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="56"/>
        <source>too many commands at once</source>
        <translation>too many commands at once</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="60"/>
        <source>arm</source>
        <translation>arm</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="69"/>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="72"/>
        <source>Command: %1</source>
        <translation>Command: %1</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="74"/>
        <source>Command refused: %1 (%2)</source>
        <translation>Command refused: %1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="77"/>
        <source>Range of motion exceeded on the %1: %2° (limit %3°)</source>
        <translation>Range of motion exceeded on the %1: %2° (limit %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="80"/>
        <source>Speed limit exceeded on the %1: %2°/s (limit %3°/s)</source>
        <translation>Speed limit exceeded on the %1: %2°/s (limit %3°/s)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="83"/>
        <source>Torque limit exceeded on the %1: %2 N·m (limit %3 N·m)</source>
        <translation>Torque limit exceeded on the %1: %2 N·m (limit %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="86"/>
        <source>Tracking error too large on the %1: %2° (limit %3°)</source>
        <translation>Tracking error too large on the %1: %2° (limit %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="89"/>
        <source>Interaction torque too large on the %1: %2 N·m (limit %3 N·m)</source>
        <translation>Interaction torque too large on the %1: %2 N·m (limit %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="92"/>
        <source>Control cycle late: %1 ms (limit %2 ms)</source>
        <translation>Control cycle late: %1 ms (limit %2 ms)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="95"/>
        <source>Torque command limited on the %1 (limit %2 N·m)</source>
        <translation>Torque command limited on the %1 (limit %2 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="98"/>
        <source>Spasm on the %1: %2 N·m (threshold %3 N·m)</source>
        <translation>Spasm on the %1: %2 N·m (threshold %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="101"/>
        <source>; spasm limit reached, session stopped</source>
        <translation>; spasm limit reached, session stopped</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="104"/>
        <source>Spasm on the %1 subsided (peak %2 N·m)</source>
        <translation>Spasm on the %1 subsided (peak %2 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="107"/>
        <source>Spasm on the %1 did not subside: session stopped</source>
        <translation>Spasm on the %1 did not subside: session stopped</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="110"/>
        <source>Pre-checks failed: the %1&apos;s position is not referenced (confirm the reference pose first)</source>
        <translation>Pre-checks failed: the %1&apos;s position is not referenced (confirm the reference pose first)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="115"/>
        <source>Pre-checks failed: the %1 is %2° from the start position (tolerance %3°)</source>
        <translation>Pre-checks failed: the %1 is %2° from the start position (tolerance %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="121"/>
        <source>Drive fault on the %1 (error code 0x%2): safe stop</source>
        <translation>Drive fault on the %1 (error code 0x%2): safe stop</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="125"/>
        <source>Brake of the %1 not released after %2 s: no torque applied, session stopped</source>
        <translation>Brake of the %1 not released after %2 s: no torque applied, session stopped</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="129"/>
        <source>Brake of the %1 not engaged %2 s after the end: drives disabled anyway</source>
        <translation>Brake of the %1 not engaged %2 s after the end: drives disabled anyway</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="133"/>
        <source>Maximum session length reached (%1 s): controlled stop</source>
        <translation>Maximum session length reached (%1 s): controlled stop</translation>
    </message>
</context>
<context>
    <name>ulel::session</name>
    <message>
        <location filename="../app/session/can_backend_choice.cpp" line="22"/>
        <source>the CAN interface must be named</source>
        <translation>the CAN interface must be named</translation>
    </message>
    <message>
        <location filename="../app/session/can_backend_choice.cpp" line="28"/>
        <source>the control period must be 1, 2, 5 or 10 ms</source>
        <translation>the control period must be 1, 2, 5 or 10 ms</translation>
    </message>
    <message>
        <location filename="../app/session/robot_referencing.cpp" line="24"/>
        <source>the CAN configuration: %1</source>
        <translation>the CAN configuration: %1</translation>
    </message>
    <message>
        <location filename="../app/session/robot_referencing.cpp" line="27"/>
        <source>the CAN bus %1: %2</source>
        <translation>the CAN bus %1: %2</translation>
    </message>
    <message>
        <location filename="../app/session/robot_referencing.cpp" line="31"/>
        <source>the drives did not start up: %1</source>
        <translation>the drives did not start up: %1</translation>
    </message>
    <message>
        <location filename="../app/session/robot_referencing.cpp" line="38"/>
        <source>the drives could not be referenced: %1</source>
        <translation>the drives could not be referenced: %1</translation>
    </message>
    <message>
        <location filename="../app/session/robot_referencing.cpp" line="47"/>
        <source>the %1 drive (node %2) is not referenced (incremental encoder): place the exoskeleton at the device&apos;s reference pose and confirm it</source>
        <translation>the %1 drive (node %2) is not referenced (incremental encoder): place the exoskeleton at the device&apos;s reference pose and confirm it</translation>
    </message>
    <message>
        <location filename="../app/session/session_recording.cpp" line="16"/>
        <source>a recorded session needs a database file (the recorder opens a connection of its own)</source>
        <translation>a recorded session needs a database file (the recorder opens a connection of its own)</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="59"/>
        <source>a session cannot be recorded as starting in the future</source>
        <translation>a session cannot be recorded as starting in the future</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="131"/>
        <source>the session cannot be planned: %1</source>
        <translation>the session cannot be planned: %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="143"/>
        <source>the real robot runs at the wall clock: a lockstep session over CAN needs drives that step per SYNC (simulated drives on the SYNC clock)</source>
        <translation>the real robot runs at the wall clock: a lockstep session over CAN needs drives that step per SYNC (simulated drives on the SYNC clock)</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="169"/>
        <source>the drives did not switch on: %1</source>
        <translation>the drives did not switch on: %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="178"/>
        <source>the robot gave no healthy sample after switching on: %1</source>
        <translation>the robot gave no healthy sample after switching on: %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="184"/>
        <source>the CAN transport failed: %1</source>
        <translation>the CAN transport failed: %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="77"/>
        <source>the arm&apos;s start pose: %1 %2° is outside %3° to %4°, the range the session may use (the limit switches %5° to %6° less the safety margin, and the patient&apos;s prescribed range)</source>
        <translation>the arm&apos;s start pose: %1 %2° is outside %3° to %4°, the range the session may use (the limit switches %5° to %6° less the safety margin, and the patient&apos;s prescribed range)</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="81"/>
        <source>the arm&apos;s start pose: %1 %2° is outside %3° to %4°, the range the session may use (the limit switches %5° to %6° less the safety margin)</source>
        <translation>the arm&apos;s start pose: %1 %2° is outside %3° to %4°, the range the session may use (the limit switches %5° to %6° less the safety margin)</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="91"/>
        <source>the session cannot be built: %1</source>
        <translation>the session cannot be built: %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="97"/>
        <source>safety configuration: %1</source>
        <translation>safety configuration: %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="104"/>
        <source>patient %1 is archived (since %2): no session can be started until the patient is restored</source>
        <translation>patient %1 is archived (since %2): no session can be started until the patient is restored</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="119"/>
        <source>protocol &quot;%1&quot; is not acceptable for patient %2:%3</source>
        <translation>protocol &quot;%1&quot; is not acceptable for patient %2:%3</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="133"/>
        <source>patient %1 (%2 m, %3 kg) is outside what the simulated arm models (height 1.0 to 2.5 m, mass 20 to 250 kg); choose another simulated arm</source>
        <translation>patient %1 (%2 m, %3 kg) is outside what the simulated arm models (height 1.0 to 2.5 m, mass 20 to 250 kg); choose another simulated arm</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="152"/>
        <source>the device&apos;s default_observer must name an observer, not &quot;none&quot;</source>
        <translation>the device&apos;s default_observer must name an observer, not &quot;none&quot;</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="192"/>
        <source>protocol &quot;%1&quot; would last %2 s (%3 min) from this start pose, longer than the device&apos;s maximum session length of %4 s (%5 min)</source>
        <translation>protocol &quot;%1&quot; would last %2 s (%3 min) from this start pose, longer than the device&apos;s maximum session length of %4 s (%5 min)</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="221"/>
        <source>the simulated arm: %1</source>
        <translation>the simulated arm: %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="230"/>
        <source>the spasticity gain must be positive (N·m·s/rad)</source>
        <translation>the spasticity gain must be positive (N·m·s/rad)</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="234"/>
        <source>the spasticity gain needs a simulated arm (one chosen, or the patient&apos;s height and mass)</source>
        <translation>the spasticity gain needs a simulated arm (one chosen, or the patient&apos;s height and mass)</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="251"/>
        <source>spasms need a simulated arm (one chosen, or the patient&apos;s height and mass)</source>
        <translation>spasms need a simulated arm (one chosen, or the patient&apos;s height and mass)</translation>
    </message>
</context>
<context>
    <name>ulel::storage</name>
    <message>
        <location filename="../app/storage/station_database.cpp" line="34"/>
        <source>&apos;%1&apos; is not a ULEL database (it is not a database file at all); it was not modified</source>
        <translation>&apos;%1&apos; is not a ULEL database (it is not a database file at all); it was not modified</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="39"/>
        <source>database &apos;%1&apos; is damaged; restore it from a backup</source>
        <translation>database &apos;%1&apos; is damaged; restore it from a backup</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="43"/>
        <source>database &apos;%1&apos; is read-only; this command writes to it</source>
        <translation>database &apos;%1&apos; is read-only; this command writes to it</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="48"/>
        <source>cannot open database &apos;%1&apos; (check the path and its permissions)</source>
        <translation>cannot open database &apos;%1&apos; (check the path and its permissions)</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="51"/>
        <source>database &apos;%1&apos; is locked by another process; try again</source>
        <translation>database &apos;%1&apos; is locked by another process; try again</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="54"/>
        <source>database &apos;%1&apos;: the disk is full</source>
        <translation>database &apos;%1&apos;: the disk is full</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="57"/>
        <source>database &apos;%1&apos;: input/output error</source>
        <translation>database &apos;%1&apos;: input/output error</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="60"/>
        <source>database &apos;%1&apos; cannot be used: %2</source>
        <translation>database &apos;%1&apos; cannot be used: %2</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="97"/>
        <source>&apos;%1&apos; is not a database file (it is not a regular file)</source>
        <translation>&apos;%1&apos; is not a database file (it is not a regular file)</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="102"/>
        <source>there is no database at &apos;%1&apos;</source>
        <translation>there is no database at &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="118"/>
        <source>database &apos;%1&apos; has schema version %2, older than version %3 of this build, and is read-only: it cannot be upgraded</source>
        <translation>database &apos;%1&apos; has schema version %2, older than version %3 of this build, and is read-only: it cannot be upgraded</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="124"/>
        <source>database &apos;%1&apos; is read-only, but it has accounts and every access to its clinical data is recorded in its audit trail; use a writable copy</source>
        <translation>database &apos;%1&apos; is read-only, but it has accounts and every access to its clinical data is recorded in its audit trail; use a writable copy</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="133"/>
        <location filename="../app/storage/station_database.cpp" line="144"/>
        <source>database &apos;%1&apos; is read-only; this command writes to it (nothing was changed)</source>
        <translation>database &apos;%1&apos; is read-only; this command writes to it (nothing was changed)</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="138"/>
        <source>cannot create the directory of the database &apos;%1&apos;</source>
        <translation>cannot create the directory of the database &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="162"/>
        <source>database &apos;%1&apos; is damaged (integrity check: %2); no session is started on it. Restore it from a backup</source>
        <translation>database &apos;%1&apos; is damaged (integrity check: %2); no session is started on it. Restore it from a backup</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="169"/>
        <source>database &apos;%1&apos; is damaged (%2); no session is started on it. Restore it from a backup</source>
        <translation>database &apos;%1&apos; is damaged (%2); no session is started on it. Restore it from a backup</translation>
    </message>
</context>
</TS>
