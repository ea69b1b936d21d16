<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>error</name>
    <message>
        <location filename="../app/text/error_text.cpp" line="22"/>
        <source>protocol &quot;{protocol}&quot; refused: </source>
        <translation>protocol &quot;{protocol}&quot; refused: </translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="24"/>
        <source>{joint}: {quantity} {value_deg}° is below the device limit {limit_deg}° ({device_limit_deg}° + {margin_deg}° margin)</source>
        <translation>{joint}: {quantity} {value_deg}° is below the device limit {limit_deg}° ({device_limit_deg}° + {margin_deg}° margin)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="28"/>
        <source>{joint}: {quantity} {value_deg}° is above the device limit {limit_deg}° ({device_limit_deg}° - {margin_deg}° margin)</source>
        <translation>{joint}: {quantity} {value_deg}° is above the device limit {limit_deg}° ({device_limit_deg}° - {margin_deg}° margin)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="33"/>
        <source>{joint}: {quantity} {value_deg}° is below the patient&apos;s prescribed minimum {limit_deg}°</source>
        <translation>{joint}: {quantity} {value_deg}° is below the patient&apos;s prescribed minimum {limit_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="37"/>
        <source>{joint}: {quantity} {value_deg}° is above the patient&apos;s prescribed maximum {limit_deg}°</source>
        <translation>{joint}: {quantity} {value_deg}° is above the patient&apos;s prescribed maximum {limit_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="40"/>
        <source>{joint}: no admissible range is left (device range minus margin, intersected with the patient&apos;s range)</source>
        <translation>{joint}: no admissible range is left (device range minus margin, intersected with the patient&apos;s range)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="45"/>
        <source>{joint}: the patient&apos;s range must have finite bounds with minimum below maximum</source>
        <translation>{joint}: the patient&apos;s range must have finite bounds with minimum below maximum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="47"/>
        <source>the range margin must be a finite, non-negative angle</source>
        <translation>the range margin must be a finite, non-negative angle</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="49"/>
        <source>the clinical speed cap must be a finite, positive speed</source>
        <translation>the clinical speed cap must be a finite, positive speed</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="52"/>
        <source>{joint}: {quantity} {value_degps}°/s exceeds the clinical cap {limit_degps}°/s</source>
        <translation>{joint}: {quantity} {value_degps}°/s exceeds the clinical cap {limit_degps}°/s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="55"/>
        <source>{joint}: {quantity} {value_degps}°/s exceeds the device nominal speed {limit_degps}°/s</source>
        <translation>{joint}: {quantity} {value_degps}°/s exceeds the device nominal speed {limit_degps}°/s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="58"/>
        <source>{joint}: minimum and maximum must be finite numbers</source>
        <translation>{joint}: minimum and maximum must be finite numbers</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="61"/>
        <source>{joint}: amplitude is 0 (minimum = maximum = {value_deg}°) on a moving joint</source>
        <translation>{joint}: amplitude is 0 (minimum = maximum = {value_deg}°) on a moving joint</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="63"/>
        <source>{joint}: maximum {max_deg}° is below minimum {min_deg}°</source>
        <translation>{joint}: maximum {max_deg}° is below minimum {min_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="65"/>
        <source>{joint}: give exactly one of period_s and peak_speed_radps</source>
        <translation>{joint}: give exactly one of period_s and peak_speed_radps</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="67"/>
        <source>{joint}: period must be a finite, positive duration (got {value_s} s)</source>
        <translation>{joint}: period must be a finite, positive duration (got {value_s} s)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="69"/>
        <source>{joint}: peak speed must be finite and positive</source>
        <translation>{joint}: peak speed must be finite and positive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="72"/>
        <source>{joint}: period {value_s} s is longer than the limit of {limit_s} s per cycle</source>
        <translation>{joint}: period {value_s} s is longer than the limit of {limit_s} s per cycle</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="74"/>
        <source>{joint}: peak speed {value_degps}°/s is too slow: one cycle would last {period_s} s, longer than the limit of {limit_s} s</source>
        <translation>{joint}: peak speed {value_degps}°/s is too slow: one cycle would last {period_s} s, longer than the limit of {limit_s} s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="78"/>
        <source>{ramp}: minimum duration must be finite and non-negative</source>
        <translation>{ramp}: minimum duration must be finite and non-negative</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="81"/>
        <source>{ramp}: minimum duration {value_s} s is longer than the limit of {limit_s} s</source>
        <translation>{ramp}: minimum duration {value_s} s is longer than the limit of {limit_s} s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="83"/>
        <source>{ramp}: acceleration limit must be finite and positive</source>
        <translation>{ramp}: acceleration limit must be finite and positive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="86"/>
        <source>{ramp}: acceleration limit {value_degps2}°/s² is below the slowest allowed {limit_degps2}°/s²</source>
        <translation>{ramp}: acceleration limit {value_degps2}°/s² is below the slowest allowed {limit_degps2}°/s²</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="89"/>
        <source>{ramp}: speed limit must be finite and positive</source>
        <translation>{ramp}: speed limit must be finite and positive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="91"/>
        <source>{ramp}: speed limit {value_degps}°/s is below the slowest allowed {limit_degps}°/s</source>
        <translation>{ramp}: speed limit {value_degps}°/s is below the slowest allowed {limit_degps}°/s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="95"/>
        <source>the session would last at least {value_s} s, longer than the device&apos;s maximum session length of {limit_s} s (fewer repetitions or sets, shorter periods or rests)</source>
        <translation>the session would last at least {value_s} s, longer than the device&apos;s maximum session length of {limit_s} s (fewer repetitions or sets, shorter periods or rests)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="98"/>
        <source>order names an unknown joint</source>
        <translation>order names an unknown joint</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="100"/>
        <source>{joint}: listed in order but does not move</source>
        <translation>{joint}: listed in order but does not move</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="101"/>
        <source>{joint}: listed twice in order</source>
        <translation>{joint}: listed twice in order</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="102"/>
        <source>{joint}: moves but is missing from order</source>
        <translation>{joint}: moves but is missing from order</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="104"/>
        <source>progressive range: start fraction must be in (0, 1]</source>
        <translation>progressive range: start fraction must be in (0, 1]</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="106"/>
        <source>progressive range: cycles must be between 1 and {max} (got {value})</source>
        <translation>progressive range: cycles must be between 1 and {max} (got {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="108"/>
        <source>{joint}: rest pose must be a finite angle</source>
        <translation>{joint}: rest pose must be a finite angle</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="109"/>
        <source>id must not be empty</source>
        <translation>id must not be empty</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="111"/>
        <source>unknown controller &quot;{name}&quot; (known: {valid})</source>
        <translation>unknown controller &quot;{name}&quot; (known: {valid})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="113"/>
        <source>unknown observer &quot;{name}&quot; (known: {valid})</source>
        <translation>unknown observer &quot;{name}&quot; (known: {valid})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="115"/>
        <source>repetitions must be between 1 and {max} (got {value})</source>
        <translation>repetitions must be between 1 and {max} (got {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="117"/>
        <source>sets must be between 1 and {max} (got {value})</source>
        <translation>sets must be between 1 and {max} (got {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="119"/>
        <source>rest between sets must be a finite, non-negative duration</source>
        <translation>rest between sets must be a finite, non-negative duration</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="121"/>
        <source>rest between sets {value_s} s is longer than the limit of {limit_s} s</source>
        <translation>rest between sets {value_s} s is longer than the limit of {limit_s} s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="123"/>
        <source>no joint moves: prescribe at least one of shoulder, elbow, wrist</source>
        <translation>no joint moves: prescribe at least one of shoulder, elbow, wrist</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="125"/>
        <source>{joint}: the arm&apos;s start pose is not finite</source>
        <translation>{joint}: the arm&apos;s start pose is not finite</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="128"/>
        <source>{joint}: the arm&apos;s start pose {value_deg}° is outside the device range {min_deg}° to {max_deg}°</source>
        <translation>{joint}: the arm&apos;s start pose {value_deg}° is outside the device range {min_deg}° to {max_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="132"/>
        <source>malformed JSON: {detail}</source>
        <translation>malformed JSON: {detail}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="133"/>
        <source>a protocol file must be a JSON object</source>
        <translation>a protocol file must be a JSON object</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="134"/>
        <source>field &apos;{field}&apos; is missing</source>
        <translation>field &apos;{field}&apos; is missing</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="135"/>
        <source>field &apos;{field}&apos; must be {expected}</source>
        <translation>field &apos;{field}&apos; must be {expected}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="136"/>
        <source>field &apos;{field}&apos; is out of range</source>
        <translation>field &apos;{field}&apos; is out of range</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="137"/>
        <source>unknown field &apos;{field}&apos;</source>
        <translation>unknown field &apos;{field}&apos;</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="139"/>
        <source>field &apos;{field}&apos; conflicts with &apos;{other}&apos;: give it once</source>
        <translation>field &apos;{field}&apos; conflicts with &apos;{other}&apos;: give it once</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="141"/>
        <source>field &apos;{field}&apos;: give either min/max or centre/amplitude, not both</source>
        <translation>field &apos;{field}&apos;: give either min/max or centre/amplitude, not both</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="143"/>
        <source>field &apos;{field}&apos;: give exactly one of period_s and peak_speed_radps/peak_speed_degps</source>
        <translation>field &apos;{field}&apos;: give exactly one of period_s and peak_speed_radps/peak_speed_degps</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="146"/>
        <source>field &apos;{field}&apos; must hold 3 angles (shoulder, elbow, wrist)</source>
        <translation>field &apos;{field}&apos; must hold 3 angles (shoulder, elbow, wrist)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="149"/>
        <source>field &apos;{field}&apos; must be &quot;{expected}&quot; (this is not a ULEL protocol file)</source>
        <translation>field &apos;{field}&apos; must be &quot;{expected}&quot; (this is not a ULEL protocol file)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="152"/>
        <source>field &apos;{field}&apos; is {version}: unsupported (this build reads version {supported})</source>
        <translation>field &apos;{field}&apos; is {version}: unsupported (this build reads version {supported})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="155"/>
        <source>field &apos;{field}&apos; must be &quot;sequential&quot; or &quot;simultaneous&quot; (got &quot;{value}&quot;)</source>
        <translation>field &apos;{field}&apos; must be &quot;sequential&quot; or &quot;simultaneous&quot; (got &quot;{value}&quot;)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="158"/>
        <source>field &apos;{field}&apos; must list joint names &quot;shoulder&quot;, &quot;elbow&quot;, &quot;wrist&quot; (got {value})</source>
        <translation>field &apos;{field}&apos; must list joint names &quot;shoulder&quot;, &quot;elbow&quot;, &quot;wrist&quot; (got {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="160"/>
        <source>cannot open &apos;{path}&apos;: {reason}</source>
        <translation>cannot open &apos;{path}&apos;: {reason}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="161"/>
        <source>cannot read &apos;{path}&apos;: {reason}</source>
        <translation>cannot read &apos;{path}&apos;: {reason}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="162"/>
        <source>cannot write &apos;{path}&apos;: {reason}</source>
        <translation>cannot write &apos;{path}&apos;: {reason}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="164"/>
        <source>&apos;{path}&apos; is not a regular file ({kind}); refused</source>
        <translation>&apos;{path}&apos; is not a regular file ({kind}); refused</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="166"/>
        <source>&apos;{path}&apos; is larger than the limit of {limit_bytes} bytes; refused</source>
        <translation>&apos;{path}&apos; is larger than the limit of {limit_bytes} bytes; refused</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="169"/>
        <source>&apos;{path}&apos; is read-only; not replaced (make it writable first to overwrite it)</source>
        <translation>&apos;{path}&apos; is read-only; not replaced (make it writable first to overwrite it)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="170"/>
        <source>&apos;{path}&apos; does not name a file</source>
        <translation>&apos;{path}&apos; does not name a file</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="173"/>
        <source>device configuration: malformed JSON: {detail}</source>
        <translation>device configuration: malformed JSON: {detail}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="175"/>
        <source>the device configuration must be a JSON object</source>
        <translation>the device configuration must be a JSON object</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="177"/>
        <source>device configuration: unknown field &apos;{field}&apos;</source>
        <translation>device configuration: unknown field &apos;{field}&apos;</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="179"/>
        <source>device configuration: field &apos;{field}&apos; must be {expected}</source>
        <translation>device configuration: field &apos;{field}&apos; must be {expected}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="181"/>
        <source>device configuration: field &apos;format&apos; must be &quot;{expected}&quot;</source>
        <translation>device configuration: field &apos;format&apos; must be &quot;{expected}&quot;</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="184"/>
        <source>unsupported device configuration version {version} (this build reads version {supported})</source>
        <translation>unsupported device configuration version {version} (this build reads version {supported})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="186"/>
        <source>invalid device configuration: {problem}</source>
        <translation>invalid device configuration: {problem}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="187"/>
        <source>cannot read device configuration &apos;{path}&apos;</source>
        <translation>cannot read device configuration &apos;{path}&apos;</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="189"/>
        <source>cannot write device configuration &apos;{path}&apos;</source>
        <translation>cannot write device configuration &apos;{path}&apos;</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="191"/>
        <source>no patient with id {id}</source>
        <translation>no patient with id {id}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="193"/>
        <source>no patient with identifier &apos;{identifier}&apos;</source>
        <translation>no patient with identifier &apos;{identifier}&apos;</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="194"/>
        <source>no protocol with id &apos;{id}&apos;</source>
        <translation>no protocol with id &apos;{id}&apos;</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="195"/>
        <source>no session with id {id}</source>
        <translation>no session with id {id}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="196"/>
        <source>no therapist with id {id}</source>
        <translation>no therapist with id {id}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="197"/>
        <source>no therapist with username &apos;{username}&apos;</source>
        <translation>no therapist with username &apos;{username}&apos;</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="199"/>
        <source>database &apos;{path}&apos; has schema version {version}, newer than version {supported} supported by this build; it was not modified (update the application)</source>
        <translation>database &apos;{path}&apos; has schema version {version}, newer than version {supported} supported by this build; it was not modified (update the application)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="203"/>
        <source>database &apos;{path}&apos; has an invalid negative schema version</source>
        <translation>database &apos;{path}&apos; has an invalid negative schema version</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="205"/>
        <source>database &apos;{path}&apos; is not a ULEL database (its application_id is {application_id}); it was not modified</source>
        <translation>database &apos;{path}&apos; is not a ULEL database (its application_id is {application_id}); it was not modified</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="209"/>
        <source>database &apos;{path}&apos; is not a ULEL database (it holds tables of another application); it was not modified</source>
        <translation>database &apos;{path}&apos; is not a ULEL database (it holds tables of another application); it was not modified</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="213"/>
        <source>schema migration {version} ({description}) failed: {message}</source>
        <translation>schema migration {version} ({description}) failed: {message}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="214"/>
        <location filename="../app/text/error_text.cpp" line="215"/>
        <source>database error: {message}</source>
        <translation>database error: {message}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="218"/>
        <source>patient identifier {problem} (an identifier is 1 to {max_characters} characters, without control or invisible characters or white space at either end)</source>
        <translation>patient identifier {problem} (an identifier is 1 to {max_characters} characters, without control or invisible characters or white space at either end)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="222"/>
        <source>a patient with identifier &apos;{existing}&apos; already exists</source>
        <translation>a patient with identifier &apos;{existing}&apos; already exists</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="223"/>
        <source>patient name must not be empty</source>
        <translation>patient name must not be empty</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="224"/>
        <source>patient name is not valid UTF-8 text</source>
        <translation>patient name is not valid UTF-8 text</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="227"/>
        <source>patient birth date must be a date YYYY-MM-DD from 1900-01-01 on, got &apos;{value}&apos;</source>
        <translation>patient birth date must be a date YYYY-MM-DD from 1900-01-01 on, got &apos;{value}&apos;</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="229"/>
        <source>patient birth date {value} is in the future (today is {today})</source>
        <translation>patient birth date {value} is in the future (today is {today})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="231"/>
        <source>patient height must be a finite value in (0, {max_m}] m, got {value_m}</source>
        <translation>patient height must be a finite value in (0, {max_m}] m, got {value_m}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="234"/>
        <source>patient mass must be a finite value in (0, {max_kg}] kg, got {value_kg}</source>
        <translation>patient mass must be a finite value in (0, {max_kg}] kg, got {value_kg}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="236"/>
        <source>patient {joint} prescribed range must be finite and within ±{bound_deg}°, got [{min_deg}°, {max_deg}°]</source>
        <translation>patient {joint} prescribed range must be finite and within ±{bound_deg}°, got [{min_deg}°, {max_deg}°]</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="241"/>
        <source>patient {joint} prescribed range: minimum {min_deg}° must be below maximum {max_deg}°</source>
        <translation>patient {joint} prescribed range: minimum {min_deg}° must be below maximum {max_deg}°</translation>
    </message>
</context>
<context>
    <name>error-word</name>
    <message>
        <location filename="../app/text/error_text.cpp" line="252"/>
        <source>minimum</source>
        <translation>minimum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="253"/>
        <source>maximum</source>
        <translation>maximum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="254"/>
        <source>rest pose</source>
        <translation>rest pose</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="255"/>
        <source>peak speed</source>
        <translation>peak speed</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="256"/>
        <source>ramp-in speed limit</source>
        <translation>ramp-in speed limit</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="257"/>
        <source>ramp-out speed limit</source>
        <translation>ramp-out speed limit</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="258"/>
        <source>ramp-in</source>
        <translation>ramp-in</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="259"/>
        <source>ramp-out</source>
        <translation>ramp-out</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="260"/>
        <source>a number</source>
        <translation>a number</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="261"/>
        <source>numbers</source>
        <translation>numbers</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="262"/>
        <source>an integer</source>
        <translation>an integer</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="263"/>
        <source>a string</source>
        <translation>a string</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="264"/>
        <source>an object</source>
        <translation>an object</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="265"/>
        <source>an array</source>
        <translation>an array</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="266"/>
        <source>true or false</source>
        <translation>true or false</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="268"/>
        <source>an array of exactly 3 objects (shoulder, elbow, wrist)</source>
        <translation>an array of exactly 3 objects (shoulder, elbow, wrist)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="269"/>
        <source>a string naming an observer</source>
        <translation>a string naming an observer</translation>
    </message>
</context>
<context>
    <name>joint</name>
    <message>
        <location filename="../app/text/joint_text.cpp" line="12"/>
        <source>shoulder</source>
        <translation>shoulder</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="12"/>
        <source>elbow</source>
        <translation>elbow</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="12"/>
        <source>wrist</source>
        <translation>wrist</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="18"/>
        <source>unknown joint</source>
        <translation>unknown joint</translation>
    </message>
</context>
<context>
    <name>ulel</name>
    <message>
        <location filename="../app/main.cpp" line="25"/>
        <source>Evaluate the dynamic model (tau, M, C, G) at one state, as JSON.</source>
        <translation>Evaluate the dynamic model (tau, M, C, G) at one state, as JSON.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="28"/>
        <source>Run the simulated plant closed-loop in lockstep and print tracking figures.</source>
        <translation>Run the simulated plant closed-loop in lockstep and print tracking figures.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="32"/>
        <source>Reproduce the thesis&apos;s experiments in simulation, beside the thesis&apos;s numbers.</source>
        <translation>Reproduce the thesis&apos;s experiments in simulation, beside the thesis&apos;s numbers.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="36"/>
        <source>Identify the dynamic parameters on the simulated plant (online or least squares).</source>
        <translation>Identify the dynamic parameters on the simulated plant (online or least squares).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="38"/>
        <source>Add, edit, archive, restore, list and show patients.</source>
        <translation>Add, edit, archive, restore, list and show patients.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="40"/>
        <source>Prescribe, import, export, list and show exercise protocols.</source>
        <translation>Prescribe, import, export, list and show exercise protocols.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="42"/>
        <source>Run a therapy session and record it.</source>
        <translation>Run a therapy session and record it.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="44"/>
        <source>Print a patient&apos;s progress report.</source>
        <translation>Print a patient&apos;s progress report.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="45"/>
        <source>Simulate three CANopen EPOS4 drives on a CAN interface.</source>
        <translation>Simulate three CANopen EPOS4 drives on a CAN interface.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="47"/>
        <source>Check the CANopen drives on a CAN interface.</source>
        <translation>Check the CANopen drives on a CAN interface.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="50"/>
        <source>Demo patient and protocol, one real-time simulated session, and the report.</source>
        <translation>Demo patient and protocol, one real-time simulated session, and the report.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="52"/>
        <source>Accounts: add, list, disable, enable, passwd, policy.</source>
        <translation>Accounts: add, list, disable, enable, passwd, policy.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="54"/>
        <source>The audit trail: list, export (CSV), verify (admins).</source>
        <translation>The audit trail: list, export (CSV), verify (admins).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="59"/>
        <source>Usage: ulel &lt;command&gt; [options]</source>
        <translation>Usage: ulel &lt;command&gt; [options]</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="60"/>
        <source>The ULEL upper-limb exoskeleton therapy station.</source>
        <translation>The ULEL upper-limb exoskeleton therapy station.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="61"/>
        <source>Commands:</source>
        <translation>Commands:</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="67"/>
        <source>Run &apos;ulel &lt;command&gt; --help&apos; for a command&apos;s options.</source>
        <translation>Run &apos;ulel &lt;command&gt; --help&apos; for a command&apos;s options.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="118"/>
        <source>ulel: unknown command &apos;%1&apos;</source>
        <translation>ulel: unknown command &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>ulel::event</name>
    <message>
        <location filename="../app/text/event_text.cpp" line="29"/>
        <source>idle</source>
        <translation>idle</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="30"/>
        <source>pre-checks</source>
        <translation>pre-checks</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="31"/>
        <source>ramp-in</source>
        <translation>ramp-in</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="32"/>
        <source>exercise</source>
        <translation>exercise</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="33"/>
        <source>paused</source>
        <translation>paused</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="34"/>
        <source>ramp-out</source>
        <translation>ramp-out</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="35"/>
        <source>completed</source>
        <translation>completed</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="36"/>
        <source>stopping</source>
        <translation>stopping</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="37"/>
        <source>stopped</source>
        <translation>stopped</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="38"/>
        <source>faulted</source>
        <translation>faulted</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="41"/>
        <source>start</source>
        <translation>start</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="42"/>
        <source>pause</source>
        <translation>pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="43"/>
        <source>resume</source>
        <translation>resume</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="44"/>
        <source>stop</source>
        <translation>stop</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="45"/>
        <source>emergency stop</source>
        <translation>emergency stop</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="48"/>
        <source>the session has not started yet</source>
        <translation>the session has not started yet</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="49"/>
        <source>the session has already started</source>
        <translation>the session has already started</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="50"/>
        <source>the session is not paused</source>
        <translation>the session is not paused</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="51"/>
        <source>the session is already paused</source>
        <translation>the session is already paused</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="52"/>
        <source>the arm is not moving yet</source>
        <translation>the arm is not moving yet</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="53"/>
        <source>the session is already stopping</source>
        <translation>the session is already stopping</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="54"/>
        <source>the session has ended</source>
        <translation>the session has ended</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="55"/>
        <source>too many commands at once</source>
        <translation>too many commands at once</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="59"/>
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
        <source>Pre-checks failed: the %1 is %2° from the start position (tolerance %3°)</source>
        <translation>Pre-checks failed: the %1 is %2° from the start position (tolerance %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="114"/>
        <source>Maximum session length reached (%1 s): controlled stop</source>
        <translation>Maximum session length reached (%1 s): controlled stop</translation>
    </message>
</context>
</TS>
