<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>error</name>
    <message>
        <location filename="../app/text/error_text.cpp" line="22"/>
        <source>protocol &quot;{protocol}&quot; refused: </source>
        <translation>protocole « {protocol} » refusé : </translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="24"/>
        <source>{joint}: {quantity} {value_deg}° is below the device limit {limit_deg}° ({device_limit_deg}° + {margin_deg}° margin)</source>
        <translation>{joint} : {quantity} {value_deg}° est sous la limite de l&apos;appareil {limit_deg}° ({device_limit_deg}° + {margin_deg}° de marge)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="28"/>
        <source>{joint}: {quantity} {value_deg}° is above the device limit {limit_deg}° ({device_limit_deg}° - {margin_deg}° margin)</source>
        <translation>{joint} : {quantity} {value_deg}° dépasse la limite de l&apos;appareil {limit_deg}° ({device_limit_deg}° - {margin_deg}° de marge)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="33"/>
        <source>{joint}: {quantity} {value_deg}° is below the patient&apos;s prescribed minimum {limit_deg}°</source>
        <translation>{joint} : {quantity} {value_deg}° est sous le minimum prescrit au patient {limit_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="37"/>
        <source>{joint}: {quantity} {value_deg}° is above the patient&apos;s prescribed maximum {limit_deg}°</source>
        <translation>{joint} : {quantity} {value_deg}° dépasse le maximum prescrit au patient {limit_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="40"/>
        <source>{joint}: no admissible range is left (device range minus margin, intersected with the patient&apos;s range)</source>
        <translation>{joint} : il ne reste aucune amplitude admissible (amplitude de l&apos;appareil moins la marge, intersectée avec celle du patient)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="45"/>
        <source>{joint}: the patient&apos;s range must have finite bounds with minimum below maximum</source>
        <translation>{joint} : l&apos;amplitude du patient doit avoir des bornes finies, le minimum sous le maximum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="47"/>
        <source>the range margin must be a finite, non-negative angle</source>
        <translation>la marge d&apos;amplitude doit être un angle fini et non négatif</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="49"/>
        <source>the clinical speed cap must be a finite, positive speed</source>
        <translation>le plafond clinique de vitesse doit être une vitesse finie et positive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="52"/>
        <source>{joint}: {quantity} {value_degps}°/s exceeds the clinical cap {limit_degps}°/s</source>
        <translation>{joint} : {quantity} {value_degps}°/s dépasse le plafond clinique {limit_degps}°/s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="55"/>
        <source>{joint}: {quantity} {value_degps}°/s exceeds the device nominal speed {limit_degps}°/s</source>
        <translation>{joint} : {quantity} {value_degps}°/s dépasse la vitesse nominale de l&apos;appareil {limit_degps}°/s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="58"/>
        <source>{joint}: minimum and maximum must be finite numbers</source>
        <translation>{joint} : le minimum et le maximum doivent être des nombres finis</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="61"/>
        <source>{joint}: amplitude is 0 (minimum = maximum = {value_deg}°) on a moving joint</source>
        <translation>{joint} : amplitude nulle (minimum = maximum = {value_deg}°) sur une articulation mobilisée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="63"/>
        <source>{joint}: maximum {max_deg}° is below minimum {min_deg}°</source>
        <translation>{joint} : le maximum {max_deg}° est sous le minimum {min_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="65"/>
        <source>{joint}: give exactly one of period_s and peak_speed_radps</source>
        <translation>{joint} : indiquez soit period_s, soit peak_speed_radps</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="67"/>
        <source>{joint}: period must be a finite, positive duration (got {value_s} s)</source>
        <translation>{joint} : la période doit être une durée finie et positive (reçu {value_s} s)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="69"/>
        <source>{joint}: peak speed must be finite and positive</source>
        <translation>{joint} : la vitesse de pointe doit être finie et positive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="72"/>
        <source>{joint}: period {value_s} s is longer than the limit of {limit_s} s per cycle</source>
        <translation>{joint} : la période de {value_s} s dépasse la limite de {limit_s} s par cycle</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="74"/>
        <source>{joint}: peak speed {value_degps}°/s is too slow: one cycle would last {period_s} s, longer than the limit of {limit_s} s</source>
        <translation>{joint} : la vitesse de pointe {value_degps}°/s est trop lente : un cycle durerait {period_s} s, plus que la limite de {limit_s} s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="78"/>
        <source>{ramp}: minimum duration must be finite and non-negative</source>
        <translation>{ramp} : la durée minimale doit être finie et non négative</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="81"/>
        <source>{ramp}: minimum duration {value_s} s is longer than the limit of {limit_s} s</source>
        <translation>{ramp} : la durée minimale de {value_s} s dépasse la limite de {limit_s} s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="83"/>
        <source>{ramp}: acceleration limit must be finite and positive</source>
        <translation>{ramp} : l&apos;accélération limite doit être finie et positive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="86"/>
        <source>{ramp}: acceleration limit {value_degps2}°/s² is below the slowest allowed {limit_degps2}°/s²</source>
        <translation>{ramp} : l&apos;accélération limite {value_degps2}°/s² est sous le minimum autorisé de {limit_degps2}°/s²</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="89"/>
        <source>{ramp}: speed limit must be finite and positive</source>
        <translation>{ramp} : la vitesse limite doit être finie et positive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="91"/>
        <source>{ramp}: speed limit {value_degps}°/s is below the slowest allowed {limit_degps}°/s</source>
        <translation>{ramp} : la vitesse limite {value_degps}°/s est sous le minimum autorisé de {limit_degps}°/s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="95"/>
        <source>the session would last at least {value_s} s, longer than the device&apos;s maximum session length of {limit_s} s (fewer repetitions or sets, shorter periods or rests)</source>
        <translation>la séance durerait au moins {value_s} s, plus que la durée maximale de séance de l&apos;appareil, {limit_s} s (moins de répétitions ou de séries, des périodes ou des repos plus courts)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="98"/>
        <source>order names an unknown joint</source>
        <translation>l&apos;ordre nomme une articulation inconnue</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="100"/>
        <source>{joint}: listed in order but does not move</source>
        <translation>{joint} : figure dans l&apos;ordre mais n&apos;est pas mobilisée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="101"/>
        <source>{joint}: listed twice in order</source>
        <translation>{joint} : figure deux fois dans l&apos;ordre</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="102"/>
        <source>{joint}: moves but is missing from order</source>
        <translation>{joint} : mobilisée mais absente de l&apos;ordre</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="104"/>
        <source>progressive range: start fraction must be in (0, 1]</source>
        <translation>amplitude progressive : la fraction de départ doit être dans ]0, 1]</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="106"/>
        <source>progressive range: cycles must be between 1 and {max} (got {value})</source>
        <translation>amplitude progressive : le nombre de cycles doit être entre 1 et {max} (reçu {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="108"/>
        <source>{joint}: rest pose must be a finite angle</source>
        <translation>{joint} : la position de repos doit être un angle fini</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="109"/>
        <source>id must not be empty</source>
        <translation>l&apos;identifiant ne doit pas être vide</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="111"/>
        <source>unknown controller &quot;{name}&quot; (known: {valid})</source>
        <translation>contrôleur inconnu « {name} » (connus : {valid})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="113"/>
        <source>unknown observer &quot;{name}&quot; (known: {valid})</source>
        <translation>observateur inconnu « {name} » (connus : {valid})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="115"/>
        <source>repetitions must be between 1 and {max} (got {value})</source>
        <translation>le nombre de répétitions doit être entre 1 et {max} (reçu {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="117"/>
        <source>sets must be between 1 and {max} (got {value})</source>
        <translation>le nombre de séries doit être entre 1 et {max} (reçu {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="119"/>
        <source>rest between sets must be a finite, non-negative duration</source>
        <translation>le repos entre les séries doit être une durée finie et non négative</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="121"/>
        <source>rest between sets {value_s} s is longer than the limit of {limit_s} s</source>
        <translation>le repos de {value_s} s entre les séries dépasse la limite de {limit_s} s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="123"/>
        <source>no joint moves: prescribe at least one of shoulder, elbow, wrist</source>
        <translation>aucune articulation n&apos;est mobilisée : prescrivez au moins l&apos;épaule, le coude ou le poignet</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="125"/>
        <source>{joint}: the arm&apos;s start pose is not finite</source>
        <translation>{joint} : la position de départ du bras n&apos;est pas finie</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="128"/>
        <source>{joint}: the arm&apos;s start pose {value_deg}° is outside the device range {min_deg}° to {max_deg}°</source>
        <translation>{joint} : la position de départ du bras {value_deg}° est hors de l&apos;amplitude de l&apos;appareil, {min_deg}° à {max_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="132"/>
        <source>malformed JSON: {detail}</source>
        <translation>JSON mal formé : {detail}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="133"/>
        <source>a protocol file must be a JSON object</source>
        <translation>un fichier de protocole doit être un objet JSON</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="134"/>
        <source>field &apos;{field}&apos; is missing</source>
        <translation>le champ « {field} » manque</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="135"/>
        <source>field &apos;{field}&apos; must be {expected}</source>
        <translation>le champ « {field} » doit être {expected}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="136"/>
        <source>field &apos;{field}&apos; is out of range</source>
        <translation>le champ « {field} » est hors limites</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="137"/>
        <source>unknown field &apos;{field}&apos;</source>
        <translation>champ inconnu « {field} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="139"/>
        <source>field &apos;{field}&apos; conflicts with &apos;{other}&apos;: give it once</source>
        <translation>le champ « {field} » est en conflit avec « {other} » : donnez-le une seule fois</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="141"/>
        <source>field &apos;{field}&apos;: give either min/max or centre/amplitude, not both</source>
        <translation>champ « {field} » : donnez soit min/max, soit centre/amplitude, pas les deux</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="143"/>
        <source>field &apos;{field}&apos;: give exactly one of period_s and peak_speed_radps/peak_speed_degps</source>
        <translation>champ « {field} » : donnez soit period_s, soit peak_speed_radps/peak_speed_degps</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="146"/>
        <source>field &apos;{field}&apos; must hold 3 angles (shoulder, elbow, wrist)</source>
        <translation>le champ « {field} » doit contenir 3 angles (épaule, coude, poignet)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="149"/>
        <source>field &apos;{field}&apos; must be &quot;{expected}&quot; (this is not a ULEL protocol file)</source>
        <translation>le champ « {field} » doit valoir « {expected} » (ce n&apos;est pas un fichier de protocole ULEL)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="152"/>
        <source>field &apos;{field}&apos; is {version}: unsupported (this build reads version {supported})</source>
        <translation>le champ « {field} » vaut {version} : non pris en charge (cette version lit la version {supported})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="155"/>
        <source>field &apos;{field}&apos; must be &quot;sequential&quot; or &quot;simultaneous&quot; (got &quot;{value}&quot;)</source>
        <translation>le champ « {field} » doit valoir « sequential » ou « simultaneous » (reçu « {value} »)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="158"/>
        <source>field &apos;{field}&apos; must list joint names &quot;shoulder&quot;, &quot;elbow&quot;, &quot;wrist&quot; (got {value})</source>
        <translation>le champ « {field} » doit lister des noms d&apos;articulation « shoulder », « elbow », « wrist » (reçu {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="160"/>
        <source>cannot open &apos;{path}&apos;: {reason}</source>
        <translation>impossible d&apos;ouvrir « {path} » : {reason}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="161"/>
        <source>cannot read &apos;{path}&apos;: {reason}</source>
        <translation>impossible de lire « {path} » : {reason}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="162"/>
        <source>cannot write &apos;{path}&apos;: {reason}</source>
        <translation>impossible d&apos;écrire « {path} » : {reason}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="164"/>
        <source>&apos;{path}&apos; is not a regular file ({kind}); refused</source>
        <translation>« {path} » n&apos;est pas un fichier ordinaire ({kind}) ; refusé</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="166"/>
        <source>&apos;{path}&apos; is larger than the limit of {limit_bytes} bytes; refused</source>
        <translation>« {path} » dépasse la limite de {limit_bytes} octets ; refusé</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="169"/>
        <source>&apos;{path}&apos; is read-only; not replaced (make it writable first to overwrite it)</source>
        <translation>« {path} » est en lecture seule ; non remplacé (rendez-le d&apos;abord accessible en écriture)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="170"/>
        <source>&apos;{path}&apos; does not name a file</source>
        <translation>« {path} » ne désigne pas un fichier</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="173"/>
        <source>device configuration: malformed JSON: {detail}</source>
        <translation>configuration de l&apos;appareil : JSON mal formé : {detail}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="175"/>
        <source>the device configuration must be a JSON object</source>
        <translation>la configuration de l&apos;appareil doit être un objet JSON</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="177"/>
        <source>device configuration: unknown field &apos;{field}&apos;</source>
        <translation>configuration de l&apos;appareil : champ inconnu « {field} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="179"/>
        <source>device configuration: field &apos;{field}&apos; must be {expected}</source>
        <translation>configuration de l&apos;appareil : le champ « {field} » doit être {expected}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="181"/>
        <source>device configuration: field &apos;format&apos; must be &quot;{expected}&quot;</source>
        <translation>configuration de l&apos;appareil : le champ « format » doit valoir « {expected} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="184"/>
        <source>unsupported device configuration version {version} (this build reads version {supported})</source>
        <translation>version de configuration de l&apos;appareil {version} non prise en charge (cette version lit la version {supported})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="186"/>
        <source>invalid device configuration: {problem}</source>
        <translation>configuration de l&apos;appareil invalide : {problem}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="187"/>
        <source>cannot read device configuration &apos;{path}&apos;</source>
        <translation>impossible de lire la configuration de l&apos;appareil « {path} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="189"/>
        <source>cannot write device configuration &apos;{path}&apos;</source>
        <translation>impossible d&apos;écrire la configuration de l&apos;appareil « {path} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="191"/>
        <source>no patient with id {id}</source>
        <translation>aucun patient d&apos;id {id}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="193"/>
        <source>no patient with identifier &apos;{identifier}&apos;</source>
        <translation>aucun patient d&apos;identifiant « {identifier} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="194"/>
        <source>no protocol with id &apos;{id}&apos;</source>
        <translation>aucun protocole d&apos;identifiant « {id} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="195"/>
        <source>no session with id {id}</source>
        <translation>aucune séance d&apos;id {id}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="196"/>
        <source>no therapist with id {id}</source>
        <translation>aucun thérapeute d&apos;id {id}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="197"/>
        <source>no therapist with username &apos;{username}&apos;</source>
        <translation>aucun thérapeute de nom d&apos;utilisateur « {username} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="199"/>
        <source>database &apos;{path}&apos; has schema version {version}, newer than version {supported} supported by this build; it was not modified (update the application)</source>
        <translation>la base de données « {path} » a la version de schéma {version}, plus récente que la version {supported} que lit cette version ; elle n&apos;a pas été modifiée (mettez l&apos;application à jour)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="203"/>
        <source>database &apos;{path}&apos; has an invalid negative schema version</source>
        <translation>la base de données « {path} » a une version de schéma négative invalide</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="205"/>
        <source>database &apos;{path}&apos; is not a ULEL database (its application_id is {application_id}); it was not modified</source>
        <translation>« {path} » n&apos;est pas une base de données ULEL (son application_id est {application_id}) ; elle n&apos;a pas été modifiée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="209"/>
        <source>database &apos;{path}&apos; is not a ULEL database (it holds tables of another application); it was not modified</source>
        <translation>« {path} » n&apos;est pas une base de données ULEL (elle contient les tables d&apos;une autre application) ; elle n&apos;a pas été modifiée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="213"/>
        <source>schema migration {version} ({description}) failed: {message}</source>
        <translation>la migration de schéma {version} ({description}) a échoué : {message}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="214"/>
        <location filename="../app/text/error_text.cpp" line="215"/>
        <source>database error: {message}</source>
        <translation>erreur de la base de données : {message}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="218"/>
        <source>patient identifier {problem} (an identifier is 1 to {max_characters} characters, without control or invisible characters or white space at either end)</source>
        <translation>identifiant de patient : {problem} (un identifiant compte de 1 à {max_characters} caractères, sans caractère de contrôle ou invisible ni espace au début ou à la fin)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="222"/>
        <source>a patient with identifier &apos;{existing}&apos; already exists</source>
        <translation>un patient d&apos;identifiant « {existing} » existe déjà</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="223"/>
        <source>patient name must not be empty</source>
        <translation>le nom du patient ne doit pas être vide</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="224"/>
        <source>patient name is not valid UTF-8 text</source>
        <translation>le nom du patient n&apos;est pas un texte UTF-8 valide</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="227"/>
        <source>patient birth date must be a date YYYY-MM-DD from 1900-01-01 on, got &apos;{value}&apos;</source>
        <translation>la date de naissance du patient doit être une date AAAA-MM-JJ à partir du 1900-01-01, reçu « {value} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="229"/>
        <source>patient birth date {value} is in the future (today is {today})</source>
        <translation>la date de naissance du patient {value} est dans le futur (nous sommes le {today})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="231"/>
        <source>patient height must be a finite value in (0, {max_m}] m, got {value_m}</source>
        <translation>la taille du patient doit être une valeur finie dans ]0, {max_m}] m, reçu {value_m}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="234"/>
        <source>patient mass must be a finite value in (0, {max_kg}] kg, got {value_kg}</source>
        <translation>la masse du patient doit être une valeur finie dans ]0, {max_kg}] kg, reçu {value_kg}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="236"/>
        <source>patient {joint} prescribed range must be finite and within ±{bound_deg}°, got [{min_deg}°, {max_deg}°]</source>
        <translation>l&apos;amplitude prescrite du patient pour {joint} doit être finie et dans ±{bound_deg}°, reçu [{min_deg}°, {max_deg}°]</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="241"/>
        <source>patient {joint} prescribed range: minimum {min_deg}° must be below maximum {max_deg}°</source>
        <translation>amplitude prescrite du patient pour {joint} : le minimum {min_deg}° doit être sous le maximum {max_deg}°</translation>
    </message>
</context>
<context>
    <name>error-word</name>
    <message>
        <location filename="../app/text/error_text.cpp" line="252"/>
        <source>minimum</source>
        <translation>le minimum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="253"/>
        <source>maximum</source>
        <translation>le maximum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="254"/>
        <source>rest pose</source>
        <translation>la position de repos</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="255"/>
        <source>peak speed</source>
        <translation>la vitesse de pointe</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="256"/>
        <source>ramp-in speed limit</source>
        <translation>la vitesse limite de la rampe d&apos;entrée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="257"/>
        <source>ramp-out speed limit</source>
        <translation>la vitesse limite de la rampe de sortie</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="258"/>
        <source>ramp-in</source>
        <translation>rampe d&apos;entrée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="259"/>
        <source>ramp-out</source>
        <translation>rampe de sortie</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="260"/>
        <source>a number</source>
        <translation>un nombre</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="261"/>
        <source>numbers</source>
        <translation>des nombres</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="262"/>
        <source>an integer</source>
        <translation>un entier</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="263"/>
        <source>a string</source>
        <translation>une chaîne de caractères</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="264"/>
        <source>an object</source>
        <translation>un objet</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="265"/>
        <source>an array</source>
        <translation>un tableau</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="266"/>
        <source>true or false</source>
        <translation>true ou false</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="268"/>
        <source>an array of exactly 3 objects (shoulder, elbow, wrist)</source>
        <translation>un tableau d&apos;exactement 3 objets (épaule, coude, poignet)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="269"/>
        <source>a string naming an observer</source>
        <translation>une chaîne nommant un observateur</translation>
    </message>
</context>
<context>
    <name>joint</name>
    <message>
        <location filename="../app/text/joint_text.cpp" line="12"/>
        <source>shoulder</source>
        <translation>épaule</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="12"/>
        <source>elbow</source>
        <translation>coude</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="12"/>
        <source>wrist</source>
        <translation>poignet</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="18"/>
        <source>unknown joint</source>
        <translation>articulation inconnue</translation>
    </message>
</context>
<context>
    <name>ulel</name>
    <message>
        <location filename="../app/main.cpp" line="25"/>
        <source>Evaluate the dynamic model (tau, M, C, G) at one state, as JSON.</source>
        <translation>Évaluer le modèle dynamique (tau, M, C, G) en un état, en JSON.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="28"/>
        <source>Run the simulated plant closed-loop in lockstep and print tracking figures.</source>
        <translation>Simuler le système en boucle fermée, pas à pas, et afficher les indicateurs de suivi.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="32"/>
        <source>Reproduce the thesis&apos;s experiments in simulation, beside the thesis&apos;s numbers.</source>
        <translation>Reproduire en simulation les expériences de la thèse, à côté de ses résultats.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="36"/>
        <source>Identify the dynamic parameters on the simulated plant (online or least squares).</source>
        <translation>Identifier les paramètres dynamiques sur le système simulé (en ligne ou moindres carrés).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="38"/>
        <source>Add, edit, archive, restore, list and show patients.</source>
        <translation>Ajouter, modifier, archiver, restaurer, lister et afficher les patients.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="40"/>
        <source>Prescribe, import, export, list and show exercise protocols.</source>
        <translation>Prescrire, importer, exporter, lister et afficher les protocoles d&apos;exercice.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="42"/>
        <source>Run a therapy session and record it.</source>
        <translation>Mener une séance de rééducation et l&apos;enregistrer.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="44"/>
        <source>Print a patient&apos;s progress report.</source>
        <translation>Afficher le bilan de progression d&apos;un patient.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="45"/>
        <source>Simulate three CANopen EPOS4 drives on a CAN interface.</source>
        <translation>Simuler trois variateurs CANopen EPOS4 sur une interface CAN.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="47"/>
        <source>Check the CANopen drives on a CAN interface.</source>
        <translation>Vérifier les variateurs CANopen d&apos;une interface CAN.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="50"/>
        <source>Demo patient and protocol, one real-time simulated session, and the report.</source>
        <translation>Patient et protocole de démonstration, une séance simulée en temps réel, et le bilan.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="52"/>
        <source>Accounts: add, list, disable, enable, passwd, policy.</source>
        <translation>Comptes : ajouter, lister, désactiver, réactiver, mot de passe, règle de verrouillage.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="54"/>
        <source>The audit trail: list, export (CSV), verify (admins).</source>
        <translation>Journal d&apos;audit : lister, exporter (CSV), vérifier (administrateurs).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="59"/>
        <source>Usage: ulel &lt;command&gt; [options]</source>
        <translation>Utilisation : ulel &lt;commande&gt; [options]</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="60"/>
        <source>The ULEL upper-limb exoskeleton therapy station.</source>
        <translation>Poste de rééducation avec l&apos;exosquelette de membre supérieur ULEL.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="61"/>
        <source>Commands:</source>
        <translation>Commandes :</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="67"/>
        <source>Run &apos;ulel &lt;command&gt; --help&apos; for a command&apos;s options.</source>
        <translation>« ulel &lt;commande&gt; --help » donne les options d&apos;une commande.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="118"/>
        <source>ulel: unknown command &apos;%1&apos;</source>
        <translation>ulel : commande inconnue « %1 »</translation>
    </message>
</context>
<context>
    <name>ulel::event</name>
    <message>
        <location filename="../app/text/event_text.cpp" line="29"/>
        <source>idle</source>
        <translation>au repos</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="30"/>
        <source>pre-checks</source>
        <translation>vérifications</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="31"/>
        <source>ramp-in</source>
        <translation>montée en charge</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="32"/>
        <source>exercise</source>
        <translation>exercice</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="33"/>
        <source>paused</source>
        <translation>en pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="34"/>
        <source>ramp-out</source>
        <translation>retour</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="35"/>
        <source>completed</source>
        <translation>terminée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="36"/>
        <source>stopping</source>
        <translation>arrêt en cours</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="37"/>
        <source>stopped</source>
        <translation>arrêtée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="38"/>
        <source>faulted</source>
        <translation>en défaut</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="41"/>
        <source>start</source>
        <translation>démarrer</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="42"/>
        <source>pause</source>
        <translation>pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="43"/>
        <source>resume</source>
        <translation>reprendre</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="44"/>
        <source>stop</source>
        <translation>arrêter</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="45"/>
        <source>emergency stop</source>
        <translation>arrêt d’urgence</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="48"/>
        <source>the session has not started yet</source>
        <translation>la séance n’a pas encore commencé</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="49"/>
        <source>the session has already started</source>
        <translation>la séance a déjà commencé</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="50"/>
        <source>the session is not paused</source>
        <translation>la séance n’est pas en pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="51"/>
        <source>the session is already paused</source>
        <translation>la séance est déjà en pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="52"/>
        <source>the arm is not moving yet</source>
        <translation>le bras ne bouge pas encore</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="53"/>
        <source>the session is already stopping</source>
        <translation>la séance est déjà en cours d’arrêt</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="54"/>
        <source>the session has ended</source>
        <translation>la séance est terminée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="55"/>
        <source>too many commands at once</source>
        <translation>trop de commandes à la fois</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="59"/>
        <source>arm</source>
        <translation>bras</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="69"/>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="72"/>
        <source>Command: %1</source>
        <translation>Commande : %1</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="74"/>
        <source>Command refused: %1 (%2)</source>
        <translation>Commande refusée : %1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="77"/>
        <source>Range of motion exceeded on the %1: %2° (limit %3°)</source>
        <translation>Amplitude de mouvement dépassée (%1) : %2° (limite %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="80"/>
        <source>Speed limit exceeded on the %1: %2°/s (limit %3°/s)</source>
        <translation>Vitesse maximale dépassée (%1) : %2°/s (limite %3°/s)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="83"/>
        <source>Torque limit exceeded on the %1: %2 N·m (limit %3 N·m)</source>
        <translation>Couple maximal dépassé (%1) : %2 N·m (limite %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="86"/>
        <source>Tracking error too large on the %1: %2° (limit %3°)</source>
        <translation>Erreur de suivi trop grande (%1) : %2° (limite %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="89"/>
        <source>Interaction torque too large on the %1: %2 N·m (limit %3 N·m)</source>
        <translation>Couple d’interaction trop élevé (%1) : %2 N·m (limite %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="92"/>
        <source>Control cycle late: %1 ms (limit %2 ms)</source>
        <translation>Cycle de commande en retard : %1 ms (limite %2 ms)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="95"/>
        <source>Torque command limited on the %1 (limit %2 N·m)</source>
        <translation>Commande de couple limitée (%1) (limite %2 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="98"/>
        <source>Spasm on the %1: %2 N·m (threshold %3 N·m)</source>
        <translation>Spasme (%1) : %2 N·m (seuil %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="101"/>
        <source>; spasm limit reached, session stopped</source>
        <translation> ; nombre maximal de spasmes atteint, séance arrêtée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="104"/>
        <source>Spasm on the %1 subsided (peak %2 N·m)</source>
        <translation>Spasme (%1) apaisé (pic %2 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="107"/>
        <source>Spasm on the %1 did not subside: session stopped</source>
        <translation>Spasme (%1) persistant : séance arrêtée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="110"/>
        <source>Pre-checks failed: the %1 is %2° from the start position (tolerance %3°)</source>
        <translation>Échec des vérifications : %1 à %2° de la position de départ (tolérance %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="114"/>
        <source>Maximum session length reached (%1 s): controlled stop</source>
        <translation>Durée maximale de séance atteinte (%1 s) : arrêt contrôlé</translation>
    </message>
</context>
</TS>
