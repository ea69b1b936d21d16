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
</TS>
