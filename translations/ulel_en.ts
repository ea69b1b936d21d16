<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>ulel</name>
    <message>
        <location filename="../app/main.cpp" line="24"/>
        <source>Evaluate the dynamic model (tau, M, C, G) at one state, as JSON.</source>
        <translation>Evaluate the dynamic model (tau, M, C, G) at one state, as JSON.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="27"/>
        <source>Run the simulated plant closed-loop in lockstep and print tracking figures.</source>
        <translation>Run the simulated plant closed-loop in lockstep and print tracking figures.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="31"/>
        <source>Reproduce the thesis&apos;s experiments in simulation, beside the thesis&apos;s numbers.</source>
        <translation>Reproduce the thesis&apos;s experiments in simulation, beside the thesis&apos;s numbers.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="35"/>
        <source>Identify the dynamic parameters on the simulated plant (online or least squares).</source>
        <translation>Identify the dynamic parameters on the simulated plant (online or least squares).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="37"/>
        <source>Add, edit, archive, restore, list and show patients.</source>
        <translation>Add, edit, archive, restore, list and show patients.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="38"/>
        <source>Prescribe, import, export, list and show exercise protocols.</source>
        <translation>Prescribe, import, export, list and show exercise protocols.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="40"/>
        <source>Run a therapy session and record it.</source>
        <translation>Run a therapy session and record it.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="42"/>
        <source>Print a patient&apos;s progress report.</source>
        <translation>Print a patient&apos;s progress report.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="43"/>
        <source>Simulate three CANopen EPOS4 drives on a CAN interface.</source>
        <translation>Simulate three CANopen EPOS4 drives on a CAN interface.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="45"/>
        <source>Check the CANopen drives on a CAN interface.</source>
        <translation>Check the CANopen drives on a CAN interface.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="48"/>
        <source>Demo patient and protocol, one real-time simulated session, and the report.</source>
        <translation>Demo patient and protocol, one real-time simulated session, and the report.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="50"/>
        <source>Accounts: add, list, disable, enable, passwd, policy.</source>
        <translation>Accounts: add, list, disable, enable, passwd, policy.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="52"/>
        <source>The audit trail: list, export (CSV), verify (admins).</source>
        <translation>The audit trail: list, export (CSV), verify (admins).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="57"/>
        <source>Usage: ulel &lt;command&gt; [options]</source>
        <translation>Usage: ulel &lt;command&gt; [options]</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="58"/>
        <source>The ULEL upper-limb exoskeleton therapy station.</source>
        <translation>The ULEL upper-limb exoskeleton therapy station.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="59"/>
        <source>Commands:</source>
        <translation>Commands:</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="65"/>
        <source>Run &apos;ulel &lt;command&gt; --help&apos; for a command&apos;s options.</source>
        <translation>Run &apos;ulel &lt;command&gt; --help&apos; for a command&apos;s options.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="112"/>
        <source>ulel: unknown command &apos;%1&apos;</source>
        <translation>ulel: unknown command &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>ulel::event</name>
    <message>
        <location filename="../app/text/event_text.cpp" line="27"/>
        <source>idle</source>
        <translation>idle</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="28"/>
        <source>pre-checks</source>
        <translation>pre-checks</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="29"/>
        <source>ramp-in</source>
        <translation>ramp-in</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="30"/>
        <source>exercise</source>
        <translation>exercise</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="31"/>
        <source>paused</source>
        <translation>paused</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="32"/>
        <source>ramp-out</source>
        <translation>ramp-out</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="33"/>
        <source>completed</source>
        <translation>completed</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="34"/>
        <source>stopping</source>
        <translation>stopping</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="35"/>
        <source>stopped</source>
        <translation>stopped</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="36"/>
        <source>faulted</source>
        <translation>faulted</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="39"/>
        <source>start</source>
        <translation>start</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="40"/>
        <source>pause</source>
        <translation>pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="41"/>
        <source>resume</source>
        <translation>resume</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="42"/>
        <source>stop</source>
        <translation>stop</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="43"/>
        <source>emergency stop</source>
        <translation>emergency stop</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="46"/>
        <source>the session has not started yet</source>
        <translation>the session has not started yet</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="47"/>
        <source>the session has already started</source>
        <translation>the session has already started</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="48"/>
        <source>the session is not paused</source>
        <translation>the session is not paused</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="49"/>
        <source>the session is already paused</source>
        <translation>the session is already paused</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="50"/>
        <source>the arm is not moving yet</source>
        <translation>the arm is not moving yet</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="51"/>
        <source>the session is already stopping</source>
        <translation>the session is already stopping</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="52"/>
        <source>the session has ended</source>
        <translation>the session has ended</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="53"/>
        <source>too many commands at once</source>
        <translation>too many commands at once</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="56"/>
        <source>shoulder</source>
        <translation>shoulder</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="57"/>
        <source>elbow</source>
        <translation>elbow</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="58"/>
        <source>wrist</source>
        <translation>wrist</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="62"/>
        <source>arm</source>
        <translation>arm</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="72"/>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="75"/>
        <source>Command: %1</source>
        <translation>Command: %1</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="77"/>
        <source>Command refused: %1 (%2)</source>
        <translation>Command refused: %1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="80"/>
        <source>Range of motion exceeded on the %1: %2° (limit %3°)</source>
        <translation>Range of motion exceeded on the %1: %2° (limit %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="83"/>
        <source>Speed limit exceeded on the %1: %2°/s (limit %3°/s)</source>
        <translation>Speed limit exceeded on the %1: %2°/s (limit %3°/s)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="86"/>
        <source>Torque limit exceeded on the %1: %2 N·m (limit %3 N·m)</source>
        <translation>Torque limit exceeded on the %1: %2 N·m (limit %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="89"/>
        <source>Tracking error too large on the %1: %2° (limit %3°)</source>
        <translation>Tracking error too large on the %1: %2° (limit %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="92"/>
        <source>Interaction torque too large on the %1: %2 N·m (limit %3 N·m)</source>
        <translation>Interaction torque too large on the %1: %2 N·m (limit %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="95"/>
        <source>Control cycle late: %1 ms (limit %2 ms)</source>
        <translation>Control cycle late: %1 ms (limit %2 ms)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="98"/>
        <source>Torque command limited on the %1 (limit %2 N·m)</source>
        <translation>Torque command limited on the %1 (limit %2 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="101"/>
        <source>Spasm on the %1: %2 N·m (threshold %3 N·m)</source>
        <translation>Spasm on the %1: %2 N·m (threshold %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="104"/>
        <source>; spasm limit reached, session stopped</source>
        <translation>; spasm limit reached, session stopped</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="107"/>
        <source>Spasm on the %1 subsided (peak %2 N·m)</source>
        <translation>Spasm on the %1 subsided (peak %2 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="110"/>
        <source>Spasm on the %1 did not subside: session stopped</source>
        <translation>Spasm on the %1 did not subside: session stopped</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="113"/>
        <source>Pre-checks failed: the %1 is %2° from the start position (tolerance %3°)</source>
        <translation>Pre-checks failed: the %1 is %2° from the start position (tolerance %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="117"/>
        <source>Maximum session length reached (%1 s): controlled stop</source>
        <translation>Maximum session length reached (%1 s): controlled stop</translation>
    </message>
</context>
</TS>
