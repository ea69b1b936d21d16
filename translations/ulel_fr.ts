<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>AccessControl</name>
    <message>
        <location filename="../app/access/access_control.cpp" line="73"/>
        <source>permission denied: %1</source>
        <translation>permission refusée : %1</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="80"/>
        <source>this database has accounts: log in to %1</source>
        <translation>cette base de données a des comptes : connectez-vous pour %1</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="86"/>
        <source>the account is disabled</source>
        <translation>le compte est désactivé</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="89"/>
        <source>the role %1 may not %2</source>
        <translation>le rôle %1 ne permet pas %2</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="105"/>
        <source>this device file is not approved for sessions (new, or changed since an administrator approved it): an administrator saves the station&apos;s robot in the Settings again</source>
        <translation>ce fichier d’appareil n’est pas approuvé pour les séances (nouveau, ou modifié depuis qu’un administrateur l’a approuvé) : un administrateur enregistre à nouveau le robot du poste dans les Paramètres</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="121"/>
        <source>the first account must be an admin (ulel therapist add --username NAME --role admin)</source>
        <translation>le premier compte doit être un administrateur (ulel therapist add --username NOM --role admin)</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="130"/>
        <source>accounts exist: only an admin may create accounts</source>
        <translation>des comptes existent : seul un administrateur peut créer des comptes</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="149"/>
        <source>an admin cannot disable their own account</source>
        <translation>un administrateur ne peut pas désactiver son propre compte</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="175"/>
        <source>accounts exist: log in to act as &apos;%1&apos;</source>
        <translation>des comptes existent : connectez-vous pour agir en tant que « %1 »</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.cpp" line="181"/>
        <source>&apos;%1&apos; is a login account</source>
        <translation>« %1 » est un compte de connexion</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="51"/>
        <source>--password-stdin: no password on standard input</source>
        <translation>--password-stdin : aucun mot de passe sur l&apos;entrée standard</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="57"/>
        <source>no password: run in a terminal, or give --password-stdin or ULEL_PASSWORD</source>
        <translation>aucun mot de passe : lancez la commande dans un terminal, ou donnez --password-stdin ou ULEL_PASSWORD</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="66"/>
        <source>this database has no accounts yet: create the first admin with &apos;ulel therapist add --username NAME --role admin&apos;</source>
        <translation>cette base de données n&apos;a pas encore de compte : créez le premier administrateur avec « ulel therapist add --username NOM --role admin »</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="71"/>
        <source>this database has accounts: --user NAME is required</source>
        <translation>cette base de données a des comptes : --user NOM est obligatoire</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="114"/>
        <source>--password-stdin: no new password on standard input</source>
        <translation>--password-stdin : aucun nouveau mot de passe sur l&apos;entrée standard</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="120"/>
        <source>no new password: run in a terminal, or give --password-stdin or ULEL_NEW_PASSWORD</source>
        <translation>aucun nouveau mot de passe : lancez la commande dans un terminal, ou donnez --password-stdin ou ULEL_NEW_PASSWORD</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="124"/>
        <source>the two passwords differ; nothing was changed</source>
        <translation>les deux mots de passe diffèrent ; rien n&apos;a été modifié</translation>
    </message>
    <message>
        <location filename="../app/access/access_control.hpp" line="87"/>
        <source>login failed: wrong user name or password, or the account is disabled or locked</source>
        <translation>échec de la connexion : nom d&apos;utilisateur ou mot de passe erroné, ou compte désactivé ou verrouillé</translation>
    </message>
</context>
<context>
    <name>ExportFile</name>
    <message>
        <location filename="../app/report/export_file.cpp" line="12"/>
        <source>&apos;%1&apos; does not name a file</source>
        <translation>« %1 » ne désigne pas un fichier</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="16"/>
        <source>&apos;%1&apos; is a symbolic link, not a regular file; not replaced</source>
        <translation>« %1 » est un lien symbolique, pas un fichier ordinaire ; non remplacé</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="20"/>
        <source>&apos;%1&apos; is a directory, not a regular file; not replaced</source>
        <translation>« %1 » est un dossier, pas un fichier ordinaire ; non remplacé</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="23"/>
        <source>&apos;%1&apos; is not a regular file; not replaced</source>
        <translation>« %1 » n’est pas un fichier ordinaire ; non remplacé</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="25"/>
        <source>&apos;%1&apos; is read-only; not replaced</source>
        <translation>« %1 » est en lecture seule ; non remplacé</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="29"/>
        <source>cannot write &apos;%1&apos;: no folder &apos;%2&apos;</source>
        <translation>impossible d’écrire « %1 » : pas de dossier « %2 »</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="32"/>
        <source>cannot write &apos;%1&apos;: the folder is not writable</source>
        <translation>impossible d’écrire « %1 » : le dossier n’est pas accessible en écriture</translation>
    </message>
    <message>
        <location filename="../app/report/export_file.cpp" line="40"/>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>impossible d’écrire « %1 » : %2</translation>
    </message>
</context>
<context>
    <name>ProgressPdf</name>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="35"/>
        <source>female</source>
        <translation>femme</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="37"/>
        <source>male</source>
        <translation>homme</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="39"/>
        <source>other</source>
        <translation>autre</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="49"/>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="51"/>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="53"/>
        <source>both</source>
        <translation>les deux</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="63"/>
        <source>low</source>
        <translation>faible</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="65"/>
        <source>medium</source>
        <translation>moyenne</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="67"/>
        <source>high</source>
        <translation>élevée</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="76"/>
        <source>ULEL therapy station</source>
        <translation>Poste de thérapie ULEL</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="146"/>
        <source>Progress report</source>
        <translation>Rapport de progression</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="148"/>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="150"/>
        <source>Database: %1 · generated %2 by %3</source>
        <translation>Base de données : %1 · généré le %2 par %3</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="155"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="157"/>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="158"/>
        <source>Identifier</source>
        <translation>Identifiant</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="164"/>
        <source>Birth date</source>
        <translation>Date de naissance</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="165"/>
        <source>Sex</source>
        <translation>Sexe</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="166"/>
        <source>Affected side</source>
        <translation>Côté atteint</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="167"/>
        <source>Height / mass</source>
        <translation>Taille / masse</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="172"/>
        <source>%1 %2° to %3°</source>
        <translation>%1 de %2° à %3°</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="174"/>
        <source>%1 not prescribed</source>
        <translation>%1 non prescrit</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="176"/>
        <source>Prescribed range</source>
        <translation>Amplitude prescrite</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="178"/>
        <source>Spasm sensitivity</source>
        <translation>Sensibilité aux spasmes</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="180"/>
        <source>Archived</source>
        <translation>Archivé</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="187"/>
        <source>Sessions (%1)</source>
        <translation>Séances (%1)</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="189"/>
        <source>No session yet.</source>
        <translation>Aucune séance pour l’instant.</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="194"/>
        <location filename="../app/report/progress_pdf.cpp" line="266"/>
        <source>Joint</source>
        <translation>Articulation</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="203"/>
        <source>therapist: %1</source>
        <translation>thérapeute : %1</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="207"/>
        <source>duration %1</source>
        <translation>durée %1</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="220"/>
        <source>Note by %1, %2:</source>
        <translation>Note de %1, %2 :</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="229"/>
        <source>RTE: relative tracking error; MCV: maximal control value |u|; τh: estimated interaction torque; k, b: identified passive stiffness and viscosity. “—”: not computed or withheld.</source>
        <translation>RTE : erreur de suivi relative ; MCV : valeur maximale de commande |u| ; τh : couple d’interaction estimé ; k, b : raideur et viscosité passives identifiées. « — » : non calculé ou non retenu.</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="305"/>
        <source>Therapist&apos;s notes (patient record)</source>
        <translation>Notes du thérapeute (dossier du patient)</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="243"/>
        <source>%1: k and b withheld (%2)</source>
        <translation>%1 : k et b non retenus (%2)</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="250"/>
        <source>t = %1 s: %2</source>
        <translation>t = %1 s : %2</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="260"/>
        <source>Safety events and withheld fits</source>
        <translation>Événements de sécurité et ajustements non retenus</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="264"/>
        <source>Trend across sessions</source>
        <translation>Tendance au fil des séances</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="274"/>
        <source>first → last (slope per session)</source>
        <translation>premier → dernier (pente par séance)</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="292"/>
        <source>Trend charts</source>
        <translation>Graphiques de tendance</translation>
    </message>
    <message>
        <location filename="../app/report/progress_pdf.cpp" line="326"/>
        <source>Progress report — %1</source>
        <translation>Rapport de progression — %1</translation>
    </message>
</context>
<context>
    <name>QCommandLineParser</name>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="17"/>
        <source>Usage: %1</source>
        <translation>Utilisation : %1</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="18"/>
        <source>[options]</source>
        <translation>[options]</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="19"/>
        <source>Options:</source>
        <translation>Options :</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="20"/>
        <source>Arguments:</source>
        <translation>Arguments :</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="21"/>
        <source>Displays help on commandline options.</source>
        <translation>Affiche l&apos;aide sur les options de la ligne de commande.</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="22"/>
        <source>Displays help including Qt specific options.</source>
        <translation>Affiche l&apos;aide, options propres à Qt comprises.</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="23"/>
        <source>Displays version information.</source>
        <translation>Affiche la version.</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="24"/>
        <source>Unknown option &apos;%1&apos;.</source>
        <translation>Option inconnue « %1 ».</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="25"/>
        <source>Unknown options: %1.</source>
        <translation>Options inconnues : %1.</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="26"/>
        <source>Missing value after &apos;%1&apos;.</source>
        <translation>Valeur manquante après « %1 ».</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="27"/>
        <source>Unexpected value after &apos;%1&apos;.</source>
        <translation>Valeur inattendue après « %1 ».</translation>
    </message>
</context>
<context>
    <name>ReportPdf</name>
    <message>
        <location filename="../app/cli/report_pdf.cpp" line="23"/>
        <source>setup mode</source>
        <translation>mode configuration</translation>
    </message>
    <message>
        <location filename="../app/cli/report_pdf.cpp" line="32"/>
        <source>wrote the progress report of %1 (%2 session(s)) to %3</source>
        <translation>rapport de progression de %1 (%2 séance(s)) écrit dans %3</translation>
    </message>
</context>
<context>
    <name>ReportText</name>
    <message>
        <location filename="../app/report/report_text.cpp" line="29"/>
        <source>Relative tracking error (RTE)</source>
        <translation>Erreur de suivi relative (RTE)</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="31"/>
        <source>Maximal control value (MCV)</source>
        <translation>Valeur maximale de commande (MCV)</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="33"/>
        <source>Interaction torque τh, RMS</source>
        <translation>Couple d’interaction τh, RMS</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="35"/>
        <source>Interaction torque τh, peak</source>
        <translation>Couple d’interaction τh, crête</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="37"/>
        <source>Passive stiffness k</source>
        <translation>Raideur passive k</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="39"/>
        <source>Passive viscosity b</source>
        <translation>Viscosité passive b</translation>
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
        <translation>τh crête</translation>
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
        <translation>en cours</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="117"/>
        <source>completed</source>
        <translation>terminée</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="119"/>
        <source>stopped</source>
        <translation>arrêtée</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="121"/>
        <source>faulted</source>
        <translation>en défaut</translation>
    </message>
    <message>
        <location filename="../app/report/report_text.cpp" line="123"/>
        <source>interrupted</source>
        <translation>interrompue</translation>
    </message>
    <message>
        <location filename="../app/report/trend_chart.cpp" line="195"/>
        <source>%1 (%2): no value yet</source>
        <translation>%1 (%2) : aucune valeur pour l’instant</translation>
    </message>
</context>
<context>
    <name>ShellText</name>
    <message>
        <location filename="../app/gui/shell/shell_text.cpp" line="11"/>
        <source>login failed: wrong user name or password, or the account is disabled or locked</source>
        <translation>échec de la connexion : nom d&apos;utilisateur ou mot de passe erroné, ou compte désactivé ou verrouillé</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/shell_text.cpp" line="14"/>
        <source>the two passwords differ; nothing was changed</source>
        <translation>les deux mots de passe diffèrent ; rien n&apos;a été modifié</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/shell_text.cpp" line="27"/>
        <source>unexpected error</source>
        <translation>erreur inattendue</translation>
    </message>
</context>
<context>
    <name>StationTour</name>
    <message>
        <location filename="../app/gui/shell/station_tour.cpp" line="55"/>
        <source>cannot write &apos;%1&apos;</source>
        <translation>impossible d&apos;écrire « %1 »</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/station_tour.cpp" line="79"/>
        <source>cannot create &apos;%1&apos;</source>
        <translation>impossible de créer « %1 »</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/station_tour.cpp" line="83"/>
        <source>no temporary directory for the tour&apos;s database</source>
        <translation>aucun répertoire temporaire pour la base de données de la visite</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/station_tour.cpp" line="128"/>
        <source>the tour could not log in through the log-in screen</source>
        <translation>la visite n&apos;a pas pu se connecter par l&apos;écran de connexion</translation>
    </message>
</context>
<context>
    <name>error</name>
    <message>
        <location filename="../app/text/error_text.cpp" line="24"/>
        <source>protocol.refused</source>
        <translation>protocole « {protocol} » refusé : </translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="25"/>
        <source>protocol.range.below_device_limit</source>
        <translation>{joint} : {quantity} {value_deg}° est sous la limite de l&apos;appareil {limit_deg}° ({device_limit_deg}° + {margin_deg}° de marge)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="26"/>
        <source>protocol.range.above_device_limit</source>
        <translation>{joint} : {quantity} {value_deg}° dépasse la limite de l&apos;appareil {limit_deg}° ({device_limit_deg}° - {margin_deg}° de marge)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="27"/>
        <source>protocol.range.below_patient_minimum</source>
        <translation>{joint} : {quantity} {value_deg}° est sous le minimum prescrit au patient {limit_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="28"/>
        <source>protocol.range.above_patient_maximum</source>
        <translation>{joint} : {quantity} {value_deg}° dépasse le maximum prescrit au patient {limit_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="29"/>
        <source>protocol.range.none_admissible</source>
        <translation>{joint} : il ne reste aucune amplitude admissible (amplitude de l&apos;appareil moins la marge, intersectée avec celle du patient)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="30"/>
        <source>protocol.patient_range.invalid</source>
        <translation>{joint} : l&apos;amplitude du patient doit avoir des bornes finies, le minimum sous le maximum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="31"/>
        <source>protocol.limits.margin_invalid</source>
        <translation>la marge d&apos;amplitude doit être un angle fini et non négatif</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="32"/>
        <source>protocol.limits.speed_cap_invalid</source>
        <translation>le plafond clinique de vitesse doit être une vitesse finie et positive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="33"/>
        <source>protocol.speed.above_clinical_cap</source>
        <translation>{joint} : {quantity} {value_degps}°/s dépasse le plafond clinique {limit_degps}°/s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="34"/>
        <source>protocol.speed.above_device_nominal</source>
        <translation>{joint} : {quantity} {value_degps}°/s dépasse la vitesse nominale de l&apos;appareil {limit_degps}°/s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="35"/>
        <source>protocol.motion.not_finite</source>
        <translation>{joint} : le minimum et le maximum doivent être des nombres finis</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="36"/>
        <source>protocol.motion.zero_amplitude</source>
        <translation>{joint} : amplitude nulle (minimum = maximum = {value_deg}°) sur une articulation mobilisée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="37"/>
        <source>protocol.motion.max_below_min</source>
        <translation>{joint} : le maximum {max_deg}° est sous le minimum {min_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="38"/>
        <source>protocol.pace.exactly_one</source>
        <translation>{joint} : indiquez soit period_s, soit peak_speed_radps</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="39"/>
        <source>protocol.pace.period_invalid</source>
        <translation>{joint} : la période doit être une durée finie et positive (reçu {value_s} s)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="40"/>
        <source>protocol.pace.peak_speed_invalid</source>
        <translation>{joint} : la vitesse de pointe doit être finie et positive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="41"/>
        <source>protocol.pace.period_too_long</source>
        <translation>{joint} : la période de {value_s} s dépasse la limite de {limit_s} s par cycle</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="42"/>
        <source>protocol.pace.peak_speed_too_slow</source>
        <translation>{joint} : la vitesse de pointe {value_degps}°/s est trop lente : un cycle durerait {period_s} s, plus que la limite de {limit_s} s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="43"/>
        <source>protocol.ramp.min_duration_invalid</source>
        <translation>{ramp} : la durée minimale doit être finie et non négative</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="44"/>
        <source>protocol.ramp.min_duration_too_long</source>
        <translation>{ramp} : la durée minimale de {value_s} s dépasse la limite de {limit_s} s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="45"/>
        <source>protocol.ramp.accel_invalid</source>
        <translation>{ramp} : l&apos;accélération limite doit être finie et positive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="46"/>
        <source>protocol.ramp.accel_too_low</source>
        <translation>{ramp} : l&apos;accélération limite {value_degps2}°/s² est sous le minimum autorisé de {limit_degps2}°/s²</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="47"/>
        <source>protocol.ramp.speed_invalid</source>
        <translation>{ramp} : la vitesse limite doit être finie et positive</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="48"/>
        <source>protocol.ramp.speed_too_low</source>
        <translation>{ramp} : la vitesse limite {value_degps}°/s est sous le minimum autorisé de {limit_degps}°/s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="49"/>
        <source>protocol.session.too_long</source>
        <translation>la séance durerait au moins {value_s} s, plus que la durée maximale de séance de l&apos;appareil, {limit_s} s (moins de répétitions ou de séries, des périodes ou des repos plus courts)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="50"/>
        <source>protocol.order.unknown_joint</source>
        <translation>l&apos;ordre nomme une articulation inconnue</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="51"/>
        <source>protocol.order.not_moving</source>
        <translation>{joint} : figure dans l&apos;ordre mais n&apos;est pas mobilisée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="52"/>
        <source>protocol.order.twice</source>
        <translation>{joint} : figure deux fois dans l&apos;ordre</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="53"/>
        <source>protocol.order.missing</source>
        <translation>{joint} : mobilisée mais absente de l&apos;ordre</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="54"/>
        <source>protocol.progressive.fraction_invalid</source>
        <translation>amplitude progressive : la fraction de départ doit être dans ]0, 1]</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="55"/>
        <source>protocol.progressive.cycles_out_of_range</source>
        <translation>amplitude progressive : le nombre de cycles doit être entre 1 et {max} (reçu {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="56"/>
        <source>protocol.rest_pose.not_finite</source>
        <translation>{joint} : la position de repos doit être un angle fini</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="57"/>
        <source>protocol.id.empty</source>
        <translation>l&apos;identifiant ne doit pas être vide</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="58"/>
        <source>protocol.controller.unknown</source>
        <translation>contrôleur inconnu « {name} » (connus : {valid})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="59"/>
        <source>protocol.observer.unknown</source>
        <translation>observateur inconnu « {name} » (connus : {valid})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="60"/>
        <source>protocol.repetitions.out_of_range</source>
        <translation>le nombre de répétitions doit être entre 1 et {max} (reçu {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="61"/>
        <source>protocol.sets.out_of_range</source>
        <translation>le nombre de séries doit être entre 1 et {max} (reçu {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="62"/>
        <source>protocol.rest.invalid</source>
        <translation>le repos entre les séries doit être une durée finie et non négative</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="63"/>
        <source>protocol.rest.too_long</source>
        <translation>le repos de {value_s} s entre les séries dépasse la limite de {limit_s} s</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="64"/>
        <source>protocol.joints.none_moves</source>
        <translation>aucune articulation n&apos;est mobilisée : prescrivez au moins l&apos;épaule, le coude ou le poignet</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="65"/>
        <source>protocol.start_pose.not_finite</source>
        <translation>{joint} : la position de départ du bras n&apos;est pas finie</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="66"/>
        <source>protocol.start_pose.outside_device_range</source>
        <translation>{joint} : la position de départ du bras {value_deg}° est hors de l&apos;amplitude de l&apos;appareil, {min_deg}° à {max_deg}°</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="68"/>
        <source>protocol.file.malformed_json</source>
        <translation>JSON mal formé : {detail}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="69"/>
        <source>protocol.file.not_an_object</source>
        <translation>un fichier de protocole doit être un objet JSON</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="70"/>
        <source>protocol.file.field_missing</source>
        <translation>le champ « {field} » manque</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="71"/>
        <source>protocol.file.field_type</source>
        <translation>le champ « {field} » doit être {expected}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="72"/>
        <source>protocol.file.field_out_of_range</source>
        <translation>le champ « {field} » est hors limites</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="73"/>
        <source>protocol.file.unknown_field</source>
        <translation>champ inconnu « {field} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="74"/>
        <source>protocol.file.field_conflict</source>
        <translation>le champ « {field} » est en conflit avec « {other} » : donnez-le une seule fois</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="75"/>
        <source>protocol.file.range_exclusive</source>
        <translation>champ « {field} » : donnez soit min/max, soit centre/amplitude, pas les deux</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="76"/>
        <source>protocol.file.one_pace</source>
        <translation>champ « {field} » : donnez soit period_s, soit peak_speed_radps/peak_speed_degps</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="77"/>
        <source>protocol.file.pose_size</source>
        <translation>le champ « {field} » doit contenir 3 angles (épaule, coude, poignet)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="78"/>
        <source>protocol.file.format</source>
        <translation>le champ « {field} » doit valoir « {expected} » (ce n&apos;est pas un fichier de protocole ULEL)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="79"/>
        <source>protocol.file.version</source>
        <translation>le champ « {field} » vaut {version} : non pris en charge (cette version lit la version {supported})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="80"/>
        <source>protocol.file.mode</source>
        <translation>le champ « {field} » doit valoir « sequential » ou « simultaneous » (reçu « {value} »)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="81"/>
        <source>protocol.file.order_joint</source>
        <translation>le champ « {field} » doit lister des noms d&apos;articulation « shoulder », « elbow », « wrist » (reçu {value})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="82"/>
        <source>protocol.file.cannot_open</source>
        <translation>impossible d&apos;ouvrir « {path} » : {reason}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="83"/>
        <source>protocol.file.cannot_read</source>
        <translation>impossible de lire « {path} » : {reason}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="84"/>
        <source>protocol.file.cannot_write</source>
        <translation>impossible d&apos;écrire « {path} » : {reason}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="85"/>
        <source>protocol.file.not_regular</source>
        <translation>« {path} » n&apos;est pas un fichier ordinaire ({kind}) ; refusé</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="86"/>
        <source>protocol.file.too_large</source>
        <translation>« {path} » dépasse la limite de {limit_bytes} octets ; refusé</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="87"/>
        <source>protocol.file.read_only</source>
        <translation>« {path} » est en lecture seule ; non remplacé (rendez-le d&apos;abord accessible en écriture)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="88"/>
        <source>protocol.file.not_a_file_name</source>
        <translation>« {path} » ne désigne pas un fichier</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="90"/>
        <source>device_config.malformed_json</source>
        <translation>configuration de l&apos;appareil : JSON mal formé : {detail}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="91"/>
        <source>device_config.not_an_object</source>
        <translation>la configuration de l&apos;appareil doit être un objet JSON</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="92"/>
        <source>device_config.unknown_field</source>
        <translation>configuration de l&apos;appareil : champ inconnu « {field} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="93"/>
        <source>device_config.field_type</source>
        <translation>configuration de l&apos;appareil : le champ « {field} » doit être {expected}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="94"/>
        <source>device_config.format</source>
        <translation>configuration de l&apos;appareil : le champ « format » doit valoir « {expected} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="95"/>
        <source>device_config.version</source>
        <translation>version de configuration de l&apos;appareil {version} non prise en charge (cette version lit la version {supported})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="96"/>
        <source>device_config.invalid</source>
        <translation>configuration de l&apos;appareil invalide : {problem}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="97"/>
        <source>device_config.cannot_read</source>
        <translation>impossible de lire la configuration de l&apos;appareil « {path} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="98"/>
        <source>device_config.cannot_write</source>
        <translation>impossible d&apos;écrire la configuration de l&apos;appareil « {path} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="100"/>
        <source>database.not_found.patient</source>
        <translation>aucun patient d&apos;id {id}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="101"/>
        <source>database.not_found.patient_identifier</source>
        <translation>aucun patient d&apos;identifiant « {identifier} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="102"/>
        <source>database.not_found.protocol</source>
        <translation>aucun protocole d&apos;identifiant « {id} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="103"/>
        <source>database.not_found.session</source>
        <translation>aucune séance d&apos;id {id}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="104"/>
        <source>database.not_found.therapist</source>
        <translation>aucun thérapeute d&apos;id {id}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="105"/>
        <source>database.not_found.username</source>
        <translation>aucun thérapeute de nom d&apos;utilisateur « {username} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="106"/>
        <source>database.schema.newer</source>
        <translation>la base de données « {path} » a la version de schéma {version}, plus récente que la version {supported} que lit cette version ; elle n&apos;a pas été modifiée (mettez l&apos;application à jour)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="107"/>
        <source>database.schema.negative</source>
        <translation>la base de données « {path} » a une version de schéma négative invalide</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="108"/>
        <source>database.foreign.application_id</source>
        <translation>« {path} » n&apos;est pas une base de données ULEL (son application_id est {application_id}) ; elle n&apos;a pas été modifiée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="109"/>
        <source>database.foreign.tables</source>
        <translation>« {path} » n&apos;est pas une base de données ULEL (elle contient les tables d&apos;une autre application) ; elle n&apos;a pas été modifiée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="110"/>
        <source>database.migration.failed</source>
        <translation>la migration de schéma {version} ({description}) a échoué : {message}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="111"/>
        <source>database.failure</source>
        <translation>erreur de la base de données : {message}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="112"/>
        <source>database.sqlite</source>
        <translation>erreur de la base de données : {message}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="114"/>
        <source>clinic.name.invalid</source>
        <translation>le nom de l’établissement {problem} (une ligne de 1 à 120 caractères)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="115"/>
        <source>clinic.contact.invalid</source>
        <translation>la ligne d’adresse et de téléphone de l’établissement {problem} (une ligne de 200 caractères au plus)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="116"/>
        <source>device_config.document.invalid</source>
        <translation>la configuration de l’appareil à approuver {problem} (au plus 1 Mio de JSON)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="117"/>
        <source>session.note.invalid</source>
        <translation>la note de séance {problem} (1 à 4000 caractères de texte)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="118"/>
        <source>session.note.running</source>
        <translation>la séance {id} n’est pas terminée : rédigez sa note une fois qu’elle l’est</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="120"/>
        <source>patient.identifier.invalid</source>
        <translation>identifiant de patient : {problem} (un identifiant compte de 1 à {max_characters} caractères, sans caractère de contrôle ou invisible ni espace au début ou à la fin)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="121"/>
        <source>patient.identifier.duplicate</source>
        <translation>un patient d&apos;identifiant « {existing} » existe déjà</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="122"/>
        <source>patient.name.empty</source>
        <translation>le nom du patient ne doit pas être vide</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="123"/>
        <source>patient.name.not_utf8</source>
        <translation>le nom du patient n&apos;est pas un texte UTF-8 valide</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="124"/>
        <source>patient.birth_date.invalid</source>
        <translation>la date de naissance du patient doit être une date AAAA-MM-JJ à partir du 1900-01-01, reçu « {value} »</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="125"/>
        <source>patient.birth_date.future</source>
        <translation>la date de naissance du patient {value} est dans le futur (nous sommes le {today})</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="126"/>
        <source>patient.height.out_of_range</source>
        <translation>la taille du patient doit être une valeur finie dans ]0, {max_m}] m, reçu {value_m}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="127"/>
        <source>patient.mass.out_of_range</source>
        <translation>la masse du patient doit être une valeur finie dans ]0, {max_kg}] kg, reçu {value_kg}</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="128"/>
        <source>patient.range.out_of_bounds</source>
        <translation>l&apos;amplitude prescrite du patient pour {joint} doit être finie et dans ±{bound_deg}°, reçu [{min_deg}°, {max_deg}°]</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="129"/>
        <source>patient.range.min_not_below_max</source>
        <translation>amplitude prescrite du patient pour {joint} : le minimum {min_deg}° doit être sous le maximum {max_deg}°</translation>
    </message>
</context>
<context>
    <name>error-word</name>
    <message>
        <location filename="../app/text/error_text.cpp" line="139"/>
        <source>minimum</source>
        <translation>le minimum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="140"/>
        <source>maximum</source>
        <translation>le maximum</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="141"/>
        <source>rest pose</source>
        <translation>la position de repos</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="142"/>
        <source>peak speed</source>
        <translation>la vitesse de pointe</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="143"/>
        <source>ramp-in speed limit</source>
        <translation>la vitesse limite de la rampe d&apos;entrée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="144"/>
        <source>ramp-out speed limit</source>
        <translation>la vitesse limite de la rampe de sortie</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="145"/>
        <source>ramp-in</source>
        <translation>rampe d&apos;entrée</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="146"/>
        <source>ramp-out</source>
        <translation>rampe de sortie</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="147"/>
        <source>a number</source>
        <translation>un nombre</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="148"/>
        <source>numbers</source>
        <translation>des nombres</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="149"/>
        <source>an integer</source>
        <translation>un entier</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="150"/>
        <source>a string</source>
        <translation>une chaîne de caractères</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="151"/>
        <source>an object</source>
        <translation>un objet</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="152"/>
        <source>an array</source>
        <translation>un tableau</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="153"/>
        <source>true or false</source>
        <translation>true ou false</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="155"/>
        <source>an array of exactly 3 objects (shoulder, elbow, wrist)</source>
        <translation>un tableau d&apos;exactement 3 objets (épaule, coude, poignet)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="156"/>
        <source>a string naming an observer</source>
        <translation>une chaîne nommant un observateur</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="158"/>
        <source>is empty</source>
        <translation>est vide</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="159"/>
        <source>is not valid UTF-8 text</source>
        <translation>n’est pas un texte UTF-8 valide</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="160"/>
        <source>is too long</source>
        <translation>est trop long</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="162"/>
        <source>contains a control character (a line break, a tab, ...)</source>
        <translation>contient un caractère de contrôle (saut de ligne, tabulation, ...)</translation>
    </message>
    <message>
        <location filename="../app/text/error_text.cpp" line="163"/>
        <source>begins or ends with white space</source>
        <translation>commence ou finit par une espace</translation>
    </message>
</context>
<context>
    <name>joint</name>
    <message>
        <location filename="../app/text/joint_text.cpp" line="13"/>
        <source>shoulder</source>
        <translation>épaule</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="13"/>
        <source>elbow</source>
        <translation>coude</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="13"/>
        <source>wrist</source>
        <translation>poignet</translation>
    </message>
    <message>
        <location filename="../app/text/joint_text.cpp" line="19"/>
        <source>unknown joint</source>
        <translation>articulation inconnue</translation>
    </message>
</context>
<context>
    <name>ulel</name>
    <message>
        <location filename="../app/main.cpp" line="35"/>
        <source>The therapist&apos;s station (Qt Widgets window).</source>
        <translation>Le poste du thérapeute (fenêtre Qt Widgets).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="37"/>
        <source>Evaluate the dynamic model (tau, M, C, G) at one state, as JSON.</source>
        <translation>Évaluer le modèle dynamique (tau, M, C, G) en un état, en JSON.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="40"/>
        <source>Run the simulated plant closed-loop in lockstep and print tracking figures.</source>
        <translation>Simuler le système en boucle fermée, pas à pas, et afficher les indicateurs de suivi.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="44"/>
        <source>Reproduce the thesis&apos;s experiments in simulation, beside the thesis&apos;s numbers.</source>
        <translation>Reproduire en simulation les expériences de la thèse, à côté de ses résultats.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="48"/>
        <source>Identify the dynamic parameters on the simulated plant (online or least squares).</source>
        <translation>Identifier les paramètres dynamiques sur le système simulé (en ligne ou moindres carrés).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="50"/>
        <source>Add, edit, archive, restore, list and show patients.</source>
        <translation>Ajouter, modifier, archiver, restaurer, lister et afficher les patients.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="52"/>
        <source>Prescribe, import, export, list and show exercise protocols.</source>
        <translation>Prescrire, importer, exporter, lister et afficher les protocoles d&apos;exercice.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="54"/>
        <source>Run a therapy session and record it.</source>
        <translation>Mener une séance de rééducation et l&apos;enregistrer.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="56"/>
        <source>Print a patient&apos;s progress report.</source>
        <translation>Afficher le bilan de progression d&apos;un patient.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="57"/>
        <source>Simulate three CANopen EPOS4 drives on a CAN interface.</source>
        <translation>Simuler trois variateurs CANopen EPOS4 sur une interface CAN.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="59"/>
        <source>Check the CANopen drives on a CAN interface, or reference them.</source>
        <translation>Vérifier les variateurs CANopen d&apos;une interface CAN, ou les référencer.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="62"/>
        <source>Demo patient and protocol, one real-time simulated session, and the report.</source>
        <translation>Patient et protocole de démonstration, une séance simulée en temps réel, et le bilan.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="64"/>
        <source>Accounts: add, list, disable, enable, passwd, policy.</source>
        <translation>Comptes : ajouter, lister, désactiver, réactiver, mot de passe, règle de verrouillage.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="66"/>
        <source>The audit trail: list, export (CSV), verify (admins).</source>
        <translation>Journal d&apos;audit : lister, exporter (CSV), vérifier (administrateurs).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="69"/>
        <source>The clinic&apos;s name and contact line on the reports: show, set (admins).</source>
        <translation>Nom et coordonnées de l’établissement sur les rapports : show, set (administrateurs).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="105"/>
        <source>Usage: ulel &lt;command&gt; [options]</source>
        <translation>Utilisation : ulel &lt;commande&gt; [options]</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="106"/>
        <source>The ULEL upper-limb exoskeleton therapy station.</source>
        <translation>Poste de rééducation avec l&apos;exosquelette de membre supérieur ULEL.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="107"/>
        <source>Commands:</source>
        <translation>Commandes :</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="113"/>
        <source>Run &apos;ulel &lt;command&gt; --help&apos; for a command&apos;s options.</source>
        <translation>« ulel &lt;commande&gt; --help » donne les options d&apos;une commande.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="195"/>
        <source>ulel: unknown command &apos;%1&apos;</source>
        <translation>ulel : commande inconnue « %1 »</translation>
    </message>
</context>
<context>
    <name>ulel::app::AccountsModel</name>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="24"/>
        <source>administrator</source>
        <translation>administrateur</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="24"/>
        <source>therapist</source>
        <translation>thérapeute</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="26"/>
        <source>system account (no log-in)</source>
        <translation>compte système (sans connexion)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="27"/>
        <source>disabled</source>
        <translation>désactivé</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="28"/>
        <source>locked until %1</source>
        <translation>verrouillé jusqu&apos;à %1</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="29"/>
        <source>active</source>
        <translation>actif</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="41"/>
        <source>User name</source>
        <translation>Nom d&apos;utilisateur</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="43"/>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="45"/>
        <source>Role</source>
        <translation>Rôle</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="47"/>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_model.cpp" line="49"/>
        <source>Created (UTC)</source>
        <translation>Créé (UTC)</translation>
    </message>
</context>
<context>
    <name>ulel::app::AccountsPage</name>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="128"/>
        <location filename="../app/gui/shell/accounts_page.cpp" line="132"/>
        <source>Accounts</source>
        <translation>Comptes</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="133"/>
        <source>Disable the selected account</source>
        <translation>Désactiver le compte sélectionné</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="134"/>
        <source>Enable the selected account</source>
        <translation>Réactiver le compte sélectionné</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="135"/>
        <source>New account</source>
        <translation>Nouveau compte</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="136"/>
        <source>User name (a-z 0-9 . _ -)</source>
        <translation>Nom d&apos;utilisateur (a-z 0-9 . _ -)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="137"/>
        <source>Full name</source>
        <translation>Nom complet</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="138"/>
        <source>Role</source>
        <translation>Rôle</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="139"/>
        <source>therapist</source>
        <translation>thérapeute</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="140"/>
        <source>administrator</source>
        <translation>administrateur</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="141"/>
        <source>Password (at least 10 characters)</source>
        <translation>Mot de passe (au moins 10 caractères)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="142"/>
        <location filename="../app/gui/shell/accounts_page.cpp" line="146"/>
        <source>Password again</source>
        <translation>Mot de passe (à nouveau)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="143"/>
        <source>Create the account</source>
        <translation>Créer le compte</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="144"/>
        <source>New password for the selected account</source>
        <translation>Nouveau mot de passe du compte sélectionné</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="145"/>
        <source>New password</source>
        <translation>Nouveau mot de passe</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="147"/>
        <source>Set the password</source>
        <translation>Définir le mot de passe</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="204"/>
        <source>Account %1 created.</source>
        <translation>Compte %1 créé.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="216"/>
        <location filename="../app/gui/shell/accounts_page.cpp" line="233"/>
        <source>Select an account in the list first.</source>
        <translation>Sélectionnez d&apos;abord un compte dans la liste.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="221"/>
        <source>Account %1 enabled.</source>
        <translation>Compte %1 réactivé.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="221"/>
        <source>Account %1 disabled.</source>
        <translation>Compte %1 désactivé.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/accounts_page.cpp" line="250"/>
        <source>New password set for %1.</source>
        <translation>Nouveau mot de passe défini pour %1.</translation>
    </message>
</context>
<context>
    <name>ulel::app::AuditModel</name>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="34"/>
        <source>No.</source>
        <translation>N°</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="36"/>
        <source>Time (UTC)</source>
        <translation>Heure (UTC)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="38"/>
        <source>Account</source>
        <translation>Compte</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="40"/>
        <source>Action</source>
        <translation>Action</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="42"/>
        <source>Subject</source>
        <translation>Objet</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_model.cpp" line="44"/>
        <source>Details</source>
        <translation>Détails</translation>
    </message>
</context>
<context>
    <name>ulel::app::AuditPage</name>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="76"/>
        <location filename="../app/gui/shell/audit_page.cpp" line="81"/>
        <source>Audit trail</source>
        <translation>Journal d&apos;audit</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="82"/>
        <source>Refresh</source>
        <translation>Actualiser</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="83"/>
        <source>Verify the hash chain</source>
        <translation>Vérifier la chaîne de hachage</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="84"/>
        <source>Recomputes every row&apos;s hash, as `ulel audit verify` does.</source>
        <translation>Recalcule le hachage de chaque ligne, comme `ulel audit verify`.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="127"/>
        <source>audit trail intact: %1 entries, chain head %2</source>
        <translation>journal d&apos;audit intact : %1 entrées, tête de chaîne %2</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="132"/>
        <source>audit trail TAMPERED: %1 problem(s) in %2 entries</source>
        <translation>journal d&apos;audit FALSIFIÉ : %1 problème(s) dans %2 entrées</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/audit_page.cpp" line="134"/>
        <source>%1 at row %2: %3</source>
        <translation>%1 à la ligne %2 : %3</translation>
    </message>
</context>
<context>
    <name>ulel::app::DeviceConfigsModel</name>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="49"/>
        <source>Built-in default (model card)</source>
        <translation>Configuration intégrée par défaut (fiche du modèle)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="50"/>
        <source>Unreadable configuration: %1</source>
        <translation>Configuration illisible : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="51"/>
        <source>Custom configuration %1</source>
        <translation>Configuration personnalisée %1</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="67"/>
        <source>Configuration</source>
        <translation>Configuration</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="69"/>
        <source>Sessions</source>
        <translation>Séances</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="71"/>
        <source>First used (UTC)</source>
        <translation>Première utilisation (UTC)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="73"/>
        <source>Last used (UTC)</source>
        <translation>Dernière utilisation (UTC)</translation>
    </message>
</context>
<context>
    <name>ulel::app::DeviceConfigsPage</name>
    <message>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="51"/>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="54"/>
        <source>Device configurations</source>
        <translation>Configurations de l&apos;appareil</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="56"/>
        <source>Read-only. Sessions run with the built-in default configuration (the model card&apos;s values) unless an administrator runs one from a file (ulel session run --config FILE; hardware/examples/device-config.json is the default written out). Each session keeps the configuration it ran with; the list shows each one and how many sessions used it.</source>
        <translation>Lecture seule. Les séances utilisent la configuration intégrée par défaut (les valeurs de la fiche du modèle), sauf si un administrateur en lance une depuis un fichier (ulel session run --config FICHIER ; hardware/examples/device-config.json est la configuration par défaut écrite en clair). Chaque séance garde la configuration avec laquelle elle a été menée ; la liste montre chacune et le nombre de séances qui l&apos;ont utilisée.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="90"/>
        <source>Links: l1 %1 m, l2 %2 m, l3 %3 m, l4 %4 m, r3 %5 m. Gravity %6 m/s². Longest session %7 min. Default observer: %8. Reflected motor inertia in the nominal model: %9.</source>
        <translation>Segments : l1 %1 m, l2 %2 m, l3 %3 m, l4 %4 m, r3 %5 m. Gravité %6 m/s². Séance la plus longue %7 min. Observateur par défaut : %8. Inertie moteur ramenée dans le modèle nominal : %9.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="96"/>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_page.cpp" line="96"/>
        <source>no</source>
        <translation>non</translation>
    </message>
</context>
<context>
    <name>ulel::app::DeviceJointsModel</name>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="119"/>
        <source>Joint</source>
        <translation>Articulation</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="121"/>
        <source>Limit low (°)</source>
        <translation>Butée basse (°)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="123"/>
        <source>Limit high (°)</source>
        <translation>Butée haute (°)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="125"/>
        <source>Nominal speed (°/s)</source>
        <translation>Vitesse nominale (°/s)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="127"/>
        <source>Nominal torque (N·m)</source>
        <translation>Couple nominal (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="129"/>
        <source>Peak torque (N·m)</source>
        <translation>Couple crête (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/device_configs_model.cpp" line="131"/>
        <source>Transmission ratio</source>
        <translation>Rapport de transmission</translation>
    </message>
</context>
<context>
    <name>ulel::app::LivePlot</name>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="165"/>
        <source>time (s, 0 = now)</source>
        <translation>temps (s, 0 = maintenant)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="166"/>
        <source>angle (°)</source>
        <translation>angle (°)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="167"/>
        <source>torque (N·m)</source>
        <translation>couple (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="168"/>
        <source>q measured</source>
        <translation>q mesuré</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="169"/>
        <source>q_d reference</source>
        <translation>q_d consigne</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="170"/>
        <source>u command</source>
        <translation>u commande</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="171"/>
        <source>τh estimated</source>
        <translation>τh estimé</translation>
    </message>
    <message>
        <location filename="../app/gui/session/live_plot.cpp" line="172"/>
        <location filename="../app/gui/session/live_plot.cpp" line="173"/>
        <source>spasm threshold</source>
        <translation>seuil de spasme</translation>
    </message>
</context>
<context>
    <name>ulel::app::LoginScreen</name>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="167"/>
        <location filename="../app/gui/shell/login_screen.cpp" line="170"/>
        <source>Log in</source>
        <translation>Se connecter</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="168"/>
        <source>User name</source>
        <translation>Nom d&apos;utilisateur</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="169"/>
        <location filename="../app/gui/shell/login_screen.cpp" line="178"/>
        <source>Password</source>
        <translation>Mot de passe</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="171"/>
        <source>Welcome: create the first administrator</source>
        <translation>Bienvenue : créez le premier administrateur</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="173"/>
        <source>This database has no account yet. The first account is an administrator: it creates the therapists&apos; accounts and sees the audit trail. The password needs at least 10 characters and must not be the user name.</source>
        <translation>Cette base de données n&apos;a encore aucun compte. Le premier compte est un administrateur : il crée les comptes des thérapeutes et consulte le journal d&apos;audit. Le mot de passe doit compter au moins 10 caractères et être différent du nom d&apos;utilisateur.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="176"/>
        <source>User name (a-z 0-9 . _ -)</source>
        <translation>Nom d&apos;utilisateur (a-z 0-9 . _ -)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="177"/>
        <source>Full name</source>
        <translation>Nom complet</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="179"/>
        <source>Password again</source>
        <translation>Mot de passe (à nouveau)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="180"/>
        <source>Also add the demo clinic (sample patients, example protocols, simulated sessions)</source>
        <translation>Ajouter aussi la clinique de démonstration (patients fictifs, protocoles d&apos;exemple, séances simulées)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="181"/>
        <source>For a first look at the station; not for a clinic&apos;s real database.</source>
        <translation>Pour découvrir le poste ; pas pour la vraie base de données d&apos;une clinique.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="182"/>
        <source>Create the administrator and log in</source>
        <translation>Créer l&apos;administrateur et se connecter</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="214"/>
        <location filename="../app/gui/shell/login_screen.cpp" line="244"/>
        <source>Checking the password…</source>
        <translation>Vérification du mot de passe…</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/login_screen.cpp" line="244"/>
        <source>Creating the administrator and the demo clinic…</source>
        <translation>Création de l&apos;administrateur et de la clinique de démonstration…</translation>
    </message>
</context>
<context>
    <name>ulel::app::MainWindow</name>
    <message>
        <location filename="../app/gui/main_window.cpp" line="168"/>
        <location filename="../app/gui/main_window.cpp" line="169"/>
        <source>ULEL therapy station</source>
        <translation>Poste de thérapie ULEL</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="170"/>
        <source>Log off</source>
        <translation>Se déconnecter</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="171"/>
        <source>EMERGENCY STOP (F12)</source>
        <translation>ARRÊT D&apos;URGENCE (F12)</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="172"/>
        <source>Zero torque and brakes at once, then the session stops. Shortcut: F12.</source>
        <translation>Couple nul et freins immédiatement, puis la séance s&apos;arrête. Raccourci : F12.</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="173"/>
        <source>Emergency stop</source>
        <translation>Arrêt d&apos;urgence</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="182"/>
        <source>Logged in: %1 (%2)</source>
        <translation>Connecté : %1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="184"/>
        <source>Setup mode: no account yet</source>
        <translation>Mode installation : aucun compte pour l&apos;instant</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cpp" line="186"/>
        <source>Nobody logged in</source>
        <translation>Personne n&apos;est connecté</translation>
    </message>
</context>
<context>
    <name>ulel::app::PatientEditor</name>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="63"/>
        <source>Select a patient in the list, or press &quot;New patient&quot;.</source>
        <translation>Choisissez un patient dans la liste, ou appuyez sur « Nouveau patient ».</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="64"/>
        <source>&amp;ID</source>
        <translation>&amp;Identifiant</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="65"/>
        <source>e.g. hospital number; unique, not case-sensitive</source>
        <translation>p. ex. numéro hospitalier ; unique, sans distinction de casse</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="66"/>
        <source>&amp;Name</source>
        <translation>&amp;Nom</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="67"/>
        <source>&amp;Birth date</source>
        <translation>Date de &amp;naissance</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="68"/>
        <source>YYYY-MM-DD (optional)</source>
        <translation>AAAA-MM-JJ (facultatif)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="69"/>
        <source>Se&amp;x</source>
        <translation>Se&amp;xe</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="70"/>
        <source>unspecified</source>
        <translation>non précisé</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="70"/>
        <source>female</source>
        <translation>féminin</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="70"/>
        <source>male</source>
        <translation>masculin</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="70"/>
        <source>other</source>
        <translation>autre</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="72"/>
        <source>&amp;Height (m)</source>
        <translation>&amp;Taille (m)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="73"/>
        <location filename="../app/gui/patients/patient_editor.cpp" line="75"/>
        <source>optional, e.g. %1</source>
        <translation>facultatif, p. ex. %1</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="74"/>
        <source>&amp;Mass (kg)</source>
        <translation>&amp;Masse (kg)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="76"/>
        <source>Affected si&amp;de</source>
        <translation>&amp;Côté atteint</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="77"/>
        <source>none</source>
        <translation>aucun</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="77"/>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="77"/>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="77"/>
        <source>both</source>
        <translation>les deux</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="80"/>
        <source>Prescribed range of motion, degrees (flexion positive; leave both empty for no prescription)</source>
        <translation>Amplitude de mouvement prescrite, en degrés (flexion positive ; laisser les deux vides pour aucune prescription)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="85"/>
        <source>%1 (°)</source>
        <translation>%1 (°)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="86"/>
        <source>to</source>
        <translation>à</translation>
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
        <translation>%1 : minimum, en degrés</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="90"/>
        <source>%1 maximum, degrees</source>
        <translation>%1 : maximum, en degrés</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="92"/>
        <source>&amp;Spasm sensitivity</source>
        <translation>&amp;Sensibilité aux spasmes</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="93"/>
        <source>low</source>
        <translation>faible</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="93"/>
        <source>medium</source>
        <translation>moyenne</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="93"/>
        <source>high</source>
        <translation>élevée</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="96"/>
        <source>N&amp;otes</source>
        <translation>N&amp;otes</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="97"/>
        <source>Save</source>
        <translation>Enregistrer</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="98"/>
        <source>Discard changes</source>
        <translation>Annuler les modifications</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="99"/>
        <source>Archive</source>
        <translation>Archiver</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="101"/>
        <source>Hide the patient from the list and refuse new sessions; every recorded session stays in the reports. Nothing is deleted; Restore undoes it.</source>
        <translation>Masque le patient de la liste et refuse toute nouvelle séance ; chaque séance enregistrée reste dans les rapports. Rien n’est supprimé ; Restaurer annule l’archivage.</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="103"/>
        <source>Restore</source>
        <translation>Restaurer</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="104"/>
        <source>Make the archived patient active again</source>
        <translation>Rendre le patient archivé de nouveau actif</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="105"/>
        <source>New patient</source>
        <translation>Nouveau patient</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="106"/>
        <source>Patient %1</source>
        <translation>Patient %1</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="113"/>
        <source>A session pauses on a spasm above %1 / %2 / %3 N·m (shoulder / elbow / wrist).</source>
        <translation>Une séance se met en pause lors d’un spasme au-delà de %1 / %2 / %3 N·m (épaule / coude / poignet).</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="220"/>
        <location filename="../app/gui/patients/patient_editor.cpp" line="256"/>
        <source>&apos;%1&apos; is not a number</source>
        <translation>« %1 » n’est pas un nombre</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="249"/>
        <source>give both the minimum and the maximum, or leave both empty</source>
        <translation>indiquez le minimum et le maximum, ou laissez les deux vides</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="301"/>
        <source>Patient %1 created.</source>
        <translation>Patient %1 créé.</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="310"/>
        <source>Nothing changed.</source>
        <translation>Aucune modification.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/patients/patient_editor.cpp" line="311"/>
        <source>Saved (%n field(s) changed).</source>
        <translation>
            <numerusform>Enregistré (%n champ modifié).</numerusform>
            <numerusform>Enregistré (%n champs modifiés).</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="352"/>
        <source>Patient archived: no new session can be started; its sessions stay in the reports.</source>
        <translation>Patient archivé : aucune nouvelle séance ne peut être lancée ; ses séances restent dans les rapports.</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="353"/>
        <source>Patient restored.</source>
        <translation>Patient restauré.</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_editor.cpp" line="364"/>
        <source>Archived since %1: no new session can be started; its sessions stay in the reports.</source>
        <translation>Archivé depuis le %1 : aucune nouvelle séance ne peut être lancée ; ses séances restent dans les rapports.</translation>
    </message>
</context>
<context>
    <name>ulel::app::PatientTableModel</name>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="19"/>
        <source>never</source>
        <translation>jamais</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="42"/>
        <source>%1: fewer than two completed sessions with an RTE</source>
        <translation>%1 : moins de deux séances terminées avec une RTE</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="43"/>
        <source>%1 RTE: %2 % in the last completed session, %3 % in the one before</source>
        <translation>%1, RTE : %2 % lors de la dernière séance terminée, %3 % lors de la précédente</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="50"/>
        <source>%1: fewer than two completed sessions with an MCV</source>
        <translation>%1 : moins de deux séances terminées avec une MCV</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="51"/>
        <source>%1 MCV: %2 N·m in the last completed session, %3 N·m in the one before</source>
        <translation>MCV %1 : %2 N·m lors de la dernière séance terminée, %3 N·m lors de la précédente</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="105"/>
        <source>better</source>
        <translation>progrès</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="107"/>
        <source>worse</source>
        <translation>recul</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="109"/>
        <source>steady</source>
        <translation>stable</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="113"/>
        <source>n/a</source>
        <comment>no trend: fewer than two completed sessions with the value</comment>
        <translation>n.d.</translation>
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
        <translation>%1 : RTE %2, MCV %3</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="238"/>
        <source>Shoulder
trends</source>
        <translation>Épaule
tendances</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="240"/>
        <source>Elbow
trends</source>
        <translation>Coude
tendances</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="242"/>
        <source>Wrist
trends</source>
        <translation>Poignet
tendances</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="185"/>
        <source>%1 (archived)</source>
        <translation>%1 (archivé)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="219"/>
        <source>Sessions completed (stopped ones not counted)</source>
        <translation>Séances terminées (les séances arrêtées ne comptent pas)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="220"/>
        <source>Date of the last session, whatever its outcome</source>
        <translation>Date de la dernière séance, quelle qu’en soit l’issue</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="222"/>
        <source>Trends of the %1 over the last two completed sessions. RTE (tracking error): lower is better, the arm followed the prescribed motion more closely. MCV (maximal control torque |u|): lower is better, the drive needed less torque to move the limb. The arrow shows the way the value went; steady: within 5 %; n/a: fewer than two completed sessions with the value.</source>
        <translation>Tendances (%1) sur les deux dernières séances terminées. RTE (erreur de suivi) : plus basse, c’est mieux, le bras a suivi le mouvement prescrit de plus près. MCV (couple de commande maximal |u|) : plus basse, c’est mieux, l’entraînement a eu besoin de moins de couple pour mouvoir le membre. La flèche montre le sens de la variation ; stable : à 5 % près ; n.d. : moins de deux séances terminées avec la valeur.</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="230"/>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="232"/>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="234"/>
        <source>Last
session</source>
        <translation>Dernière
séance</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patient_table_model.cpp" line="236"/>
        <source>Sessions
done</source>
        <translation>Séances
terminées</translation>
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
        <translation>Rechercher par identifiant ou par nom</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="165"/>
        <source>Search patients by ID or name</source>
        <translation>Rechercher des patients par identifiant ou par nom</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="166"/>
        <source>Show archived</source>
        <translation>Afficher les archivés</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="167"/>
        <source>Also list archived patients (marked &quot;archived&quot;)</source>
        <translation>Lister aussi les patients archivés (marqués « archivé »)</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="168"/>
        <source>New patient</source>
        <translation>Nouveau patient</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="253"/>
        <source>the new patient</source>
        <translation>le nouveau patient</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="253"/>
        <source>the new patient %1</source>
        <translation>le nouveau patient %1</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="254"/>
        <source>the edits of patient %1</source>
        <translation>les modifications du patient %1</translation>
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
        <translation>Correspondant à la recherche : %1 sur %2</translation>
    </message>
    <message>
        <location filename="../app/gui/patients/patients_page.cpp" line="288"/>
        <source>Example patient</source>
        <translation>Patient exemple</translation>
    </message>
</context>
<context>
    <name>ulel::app::ProtocolEditor</name>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="119"/>
        <source>Protocol</source>
        <translation>Protocole</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="123"/>
        <source>Identifier</source>
        <translation>Identifiant</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="126"/>
        <source>Name</source>
        <translation>Nom</translation>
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
        <translation>Ordre</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="145"/>
        <source>Controller</source>
        <translation>Contrôleur</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="150"/>
        <source>Observer</source>
        <translation>Observateur</translation>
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
        <translation>Cadence</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="161"/>
        <source>Sets and repetitions</source>
        <translation>Séries et répétitions</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="166"/>
        <source>Repetitions per joint and set</source>
        <translation>Répétitions par articulation et par série</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="170"/>
        <source>Sets</source>
        <translation>Séries</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="174"/>
        <source>Rest between sets</source>
        <translation>Repos entre les séries</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="178"/>
        <source>Progressive range (CPM)</source>
        <translation>Amplitude progressive (CPM)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="184"/>
        <source>First excursion</source>
        <translation>Première excursion</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="188"/>
        <source>Cycles to the full range</source>
        <translation>Cycles jusqu’à l’amplitude complète</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="197"/>
        <source>Rest pose</source>
        <translation>Posture de repos</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="199"/>
        <source>The start and the end of the session; joints that do not move hold it.</source>
        <translation>Le début et la fin de la séance ; les articulations immobiles la gardent.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="219"/>
        <source>Ramp-in</source>
        <translation>Rampe d’entrée</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="219"/>
        <source>Ramp-out</source>
        <translation>Rampe de sortie</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="221"/>
        <source>From where the arm is to the start of the exercise.</source>
        <translation>De la position du bras au début de l’exercice.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="222"/>
        <source>From the end of the exercise to the rest pose.</source>
        <translation>De la fin de l’exercice à la posture de repos.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="212"/>
        <source>Shoulder, elbow, wrist</source>
        <translation>Épaule, coude, poignet</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="227"/>
        <source>Shortest duration</source>
        <translation>Durée minimale</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="231"/>
        <source>Speed limit</source>
        <translation>Limite de vitesse</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="235"/>
        <source>Acceleration limit</source>
        <translation>Limite d’accélération</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="298"/>
        <location filename="../app/gui/protocols/protocol_editor_joints.cpp" line="118"/>
        <source>anatomical (shoulder, elbow, wrist)</source>
        <translation>anatomique (épaule, coude, poignet)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor_issues.cpp" line="26"/>
        <source>Refused: </source>
        <translation>Refusé : </translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor_issues.cpp" line="27"/>
        <source>For this patient: </source>
        <translation>Pour ce patient : </translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor_issues.cpp" line="36"/>
        <source>For this patient: %1</source>
        <translation>Pour ce patient : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="268"/>
        <source>%1 moves</source>
        <translation>%1 en mouvement</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="269"/>
        <source>Unchecked: the joint does not move and holds its rest-pose angle</source>
        <translation>Décoché : l’articulation ne bouge pas et garde l’angle de la posture de repos</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="270"/>
        <source>period</source>
        <translation>période</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="271"/>
        <source>peak speed</source>
        <translation>vitesse de crête</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="282"/>
        <source>Unknown name “%1”</source>
        <translation>Nom inconnu « %1 »</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="283"/>
        <source>%1 (in a protocol file: “%2”)</source>
        <translation>%1 (dans un fichier de protocole : « %2 »)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="291"/>
        <source>sequential</source>
        <translation>séquentiel</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="292"/>
        <source>simultaneous</source>
        <translation>simultané</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="293"/>
        <source>sequential (one joint at a time)</source>
        <translation>séquentiel (une articulation à la fois)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="294"/>
        <source>simultaneous (all moving joints together)</source>
        <translation>simultané (toutes les articulations en mouvement ensemble)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_editor.cpp" line="296"/>
        <source>The first cycle&apos;s excursion, as a share of the prescribed one</source>
        <translation>L’excursion du premier cycle, en part de l’excursion prescrite</translation>
    </message>
</context>
<context>
    <name>ulel::app::ProtocolListModel</name>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="61"/>
        <source>template</source>
        <translation>modèle</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="73"/>
        <source>Shipped example: use it as the start of a new protocol</source>
        <translation>Exemple fourni : point de départ d’un nouveau protocole</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="74"/>
        <source>Stored protocol %1</source>
        <translation>Protocole enregistré %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="82"/>
        <source>Protocol</source>
        <translation>Protocole</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="84"/>
        <source>Identifier</source>
        <translation>Identifiant</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_list_model.cpp" line="86"/>
        <source>Stored</source>
        <translation>Enregistré</translation>
    </message>
</context>
<context>
    <name>ulel::app::ProtocolPreview</name>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="169"/>
        <source>Refused, no preview of this version (the faded curves are the last accepted one): %1</source>
        <translation>Refusé, pas d’aperçu de cette version (les courbes estompées sont la dernière version acceptée) : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="170"/>
        <source>Refused, no preview: %1</source>
        <translation>Refusé, pas d’aperçu : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="174"/>
        <source>No protocol to preview.</source>
        <translation>Aucun protocole à prévisualiser.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="178"/>
        <source>Session %1 min %2 s: ramp-in %3 s, exercise %4 s, ramp-out %5 s (from the rest pose).</source>
        <translation>Séance de %1 min %2 s : rampe d’entrée %3 s, exercice %4 s, rampe de sortie %5 s (depuis la posture de repos).</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="187"/>
        <source>Reference position q_d (°)</source>
        <translation>Position de référence q_d (°)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="188"/>
        <source>Reference speed (°/s)</source>
        <translation>Vitesse de référence (°/s)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocol_preview.cpp" line="189"/>
        <source>time (s)</source>
        <translation>temps (s)</translation>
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
        <translation>Protocoles</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="236"/>
        <source>New from template</source>
        <translation>Nouveau depuis un modèle</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="237"/>
        <source>A new protocol that starts as the selected template</source>
        <translation>Un nouveau protocole qui reprend le modèle sélectionné</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="238"/>
        <source>Duplicate</source>
        <translation>Dupliquer</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="239"/>
        <source>A new protocol that starts as the one shown (stored protocols are never changed)</source>
        <translation>Un nouveau protocole qui reprend celui affiché (les protocoles enregistrés ne sont jamais modifiés)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="240"/>
        <source>Import JSON…</source>
        <translation>Importer JSON…</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="241"/>
        <source>Export JSON…</source>
        <translation>Exporter JSON…</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="242"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="243"/>
        <source>Assign to patient</source>
        <translation>Attribuer au patient</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="244"/>
        <source>Unassign</source>
        <translation>Retirer</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="245"/>
        <source>Save protocol</source>
        <translation>Enregistrer le protocole</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="253"/>
        <source>Choose a template or a stored protocol.</source>
        <translation>Choisissez un modèle ou un protocole enregistré.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="256"/>
        <source>Template %1 (read-only): “New from template” makes a protocol of it.</source>
        <translation>Modèle %1 (lecture seule) : « Nouveau depuis un modèle » en fait un protocole.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="259"/>
        <source>Stored protocol %1 (read-only): “Duplicate” makes a changed copy.</source>
        <translation>Protocole enregistré %1 (lecture seule) : « Dupliquer » en fait une copie modifiable.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_page.cpp" line="262"/>
        <source>New protocol, not saved yet.</source>
        <translation>Nouveau protocole, pas encore enregistré.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="119"/>
        <source>%1 (copy)</source>
        <translation>%1 (copie)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="126"/>
        <source>Started from %1.</source>
        <translation>Créé à partir de %1.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="144"/>
        <source>a protocol with id &apos;%1&apos; already exists</source>
        <translation>un protocole d’identifiant « %1 » existe déjà</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="147"/>
        <source>the name must not be empty</source>
        <translation>le nom ne doit pas être vide</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="159"/>
        <source>Not saved: %1</source>
        <translation>Non enregistré : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="165"/>
        <source>Saved protocol %1.</source>
        <translation>Protocole %1 enregistré.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="174"/>
        <source>the new protocol %1</source>
        <translation>le nouveau protocole %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="183"/>
        <source>The new protocol was discarded.</source>
        <translation>Le nouveau protocole a été abandonné.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="12"/>
        <source>Import a protocol (JSON)</source>
        <translation>Importer un protocole (JSON)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="18"/>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="32"/>
        <source>Protocol files (*.json)</source>
        <translation>Fichiers de protocole (*.json)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="18"/>
        <source>All files (*)</source>
        <translation>Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="26"/>
        <source>Export the protocol (JSON)</source>
        <translation>Exporter le protocole (JSON)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="49"/>
        <source>Imported protocol %1 from %2.</source>
        <translation>Protocole %1 importé depuis %2.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="51"/>
        <source>Not imported: %1</source>
        <translation>Non importé : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="59"/>
        <source>Exported protocol %1 to %2.</source>
        <translation>Protocole %1 exporté vers %2.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_files.cpp" line="61"/>
        <source>Not exported: %1</source>
        <translation>Non exporté : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="17"/>
        <source>Assigned %1 to patient %2.</source>
        <translation>%1 attribué au patient %2.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="20"/>
        <source>Not assigned: %1</source>
        <translation>Non attribué : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="31"/>
        <source>Protocol %1 is no longer assigned.</source>
        <translation>Le protocole %1 n’est plus attribué.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="44"/>
        <source>No patient chosen (patients screen): protocols are checked against the device only.</source>
        <translation>Aucun patient choisi (écran des patients) : les protocoles sont vérifiés par rapport au dispositif seulement.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="53"/>
        <source>%1 %2° to %3°</source>
        <translation>%1 de %2° à %3°</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="56"/>
        <source>%1 (%2). Prescribed range: %3.</source>
        <translation>%1 (%2). Amplitude prescrite : %3.</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_assignment.cpp" line="59"/>
        <source>none (device limits)</source>
        <translation>aucune (limites du dispositif)</translation>
    </message>
    <message>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="203"/>
        <location filename="../app/gui/protocols/protocols_draft.cpp" line="204"/>
        <source>Not while a session runs</source>
        <translation>Pas pendant une séance</translation>
    </message>
</context>
<context>
    <name>ulel::app::ReviewPage</name>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="159"/>
        <source>Export the progress report as PDF</source>
        <translation>Exporter le rapport de progression en PDF</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="160"/>
        <source>PDF documents (*.pdf)</source>
        <translation>Documents PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="166"/>
        <source>Export the sessions table as CSV</source>
        <translation>Exporter le tableau des séances en CSV</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="166"/>
        <location filename="../app/gui/review/review_page.cpp" line="172"/>
        <source>CSV files (*.csv)</source>
        <translation>Fichiers CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="171"/>
        <source>Export the session&apos;s series as CSV</source>
        <translation>Exporter les séries de la séance en CSV</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="190"/>
        <source>The report could not be read: %1</source>
        <translation>Le rapport n’a pas pu être lu : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="204"/>
        <source>The session could not be read: %1</source>
        <translation>La séance n’a pas pu être lue : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="219"/>
        <source>&amp;Patient:</source>
        <translation>&amp;Patient :</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="220"/>
        <source>The patient whose progress is shown (also the station&apos;s current patient).</source>
        <translation>Le patient dont la progression est affichée (aussi le patient courant du poste).</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="221"/>
        <source>Export PDF report…</source>
        <translation>Exporter le rapport PDF…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="222"/>
        <source>Export sessions CSV…</source>
        <translation>Exporter les séances en CSV…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="223"/>
        <source>Open session detail</source>
        <translation>Ouvrir le détail de la séance</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="224"/>
        <source>Trends</source>
        <translation>Tendances</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="225"/>
        <source>Sessions</source>
        <translation>Séances</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="226"/>
        <source>Session detail</source>
        <translation>Détail de la séance</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="227"/>
        <source>Therapist&apos;s notes</source>
        <translation>Notes du thérapeute</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="234"/>
        <source>No patient chosen.</source>
        <translation>Aucun patient choisi.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="253"/>
        <source>Log in to see progress reports.</source>
        <translation>Connectez-vous pour voir les rapports de progression.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="272"/>
        <source>The patients could not be read: %1</source>
        <translation>Les patients n’ont pas pu être lus : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="277"/>
        <source>(archived)</source>
        <translation>(archivé)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="292"/>
        <source>Reading the report…</source>
        <translation>Lecture du rapport…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="306"/>
        <source>Reading the session&apos;s series…</source>
        <translation>Lecture des séries de la séance…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="45"/>
        <source>setup mode</source>
        <translation>mode configuration</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="51"/>
        <source>Writing the PDF report…</source>
        <translation>Écriture du rapport PDF…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="88"/>
        <location filename="../app/gui/review/review_page_export.cpp" line="111"/>
        <source>Writing the CSV file…</source>
        <translation>Écriture du fichier CSV…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="132"/>
        <source>Written: %1</source>
        <translation>Écrit : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="133"/>
        <source>Not exported: %1</source>
        <translation>Non exporté : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_export.cpp" line="145"/>
        <source>The export was not recorded in the audit trail: %1</source>
        <translation>L’export n’a pas été consigné dans le journal d’audit : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_notes.cpp" line="23"/>
        <source>%1 — %2 (%3):
%4</source>
        <translation>%1 — %2 (%3) :
%4</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_notes.cpp" line="29"/>
        <source>Session notes</source>
        <translation>Notes de séance</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_notes.cpp" line="39"/>
        <source>no session yet</source>
        <translation>aucune séance pour l’instant</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page_notes.cpp" line="40"/>
        <source>last on %1</source>
        <translation>dernière le %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/review/review_page_notes.cpp" line="42"/>
        <source>%1 (%2): %n session(s), %3</source>
        <translation>
            <numerusform>%1 (%2) : %n séance, %3</numerusform>
            <numerusform>%1 (%2) : %n séances, %3</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="332"/>
        <source>Exports wait until the running session has ended.</source>
        <translation>Les exports attendent la fin de la séance en cours.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="334"/>
        <source>The clinic&apos;s progress report: patient, sessions, trends, notes.</source>
        <translation>Le rapport de progression du cabinet : patient, séances, tendances, notes.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.cpp" line="335"/>
        <source>One row per session, machine-readable.</source>
        <translation>Une ligne par séance, lisible par machine.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/review_page.hpp" line="45"/>
        <source>Review</source>
        <translation>Bilan</translation>
    </message>
</context>
<context>
    <name>ulel::app::RobotPreCheck</name>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="24"/>
        <source>not ready to switch on</source>
        <translation>pas prêt à la mise sous tension</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="26"/>
        <source>switch on disabled</source>
        <translation>mise sous tension interdite</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="28"/>
        <source>ready to switch on</source>
        <translation>prêt à la mise sous tension</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="30"/>
        <source>switched on</source>
        <translation>sous tension</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="32"/>
        <source>operation enabled</source>
        <translation>fonctionnement activé</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="34"/>
        <source>quick stop active</source>
        <translation>arrêt rapide actif</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="36"/>
        <source>fault reaction active</source>
        <translation>réaction au défaut en cours</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="38"/>
        <source>fault</source>
        <translation>défaut</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="42"/>
        <location filename="../app/gui/session/robot_precheck.cpp" line="59"/>
        <location filename="../app/gui/session/robot_precheck.cpp" line="63"/>
        <source>unknown</source>
        <translation>inconnu</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="47"/>
        <source>unknown (heartbeat off)</source>
        <translation>inconnu (heartbeat désactivé)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="48"/>
        <source>unknown (no heartbeat)</source>
        <translation>inconnu (pas de heartbeat)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="51"/>
        <source>boot-up</source>
        <translation>démarrage</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="53"/>
        <source>stopped</source>
        <translation>arrêté</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="55"/>
        <source>operational</source>
        <translation>opérationnel</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="57"/>
        <source>pre-operational</source>
        <translation>pré-opérationnel</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="64"/>
        <source>PRESSED</source>
        <translation>ENFONCÉ</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="65"/>
        <source>released</source>
        <translation>relâché</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="71"/>
        <source>node %1 does not answer (%2)</source>
        <translation>le nœud %1 ne répond pas (%2)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="75"/>
        <source>not a CiA 402 drive (device type %1)</source>
        <translation>pas un variateur CiA 402 (type d’appareil %1)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="78"/>
        <source>its CiA 402 state cannot be read</source>
        <translation>son état CiA 402 est illisible</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="80"/>
        <source>the drive is in %1</source>
        <translation>le variateur est en état « %1 »</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="83"/>
        <source>fault %1 %2</source>
        <translation>défaut %1 %2</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="86"/>
        <source>a limit switch is pressed: move the joint off it</source>
        <translation>une fin de course est enfoncée : dégagez l’articulation</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="93"/>
        <source>Drive %1</source>
        <translation>Variateur %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="108"/>
        <source>No real robot on this station: sessions run on the simulated arm.</source>
        <translation>Pas de robot réel sur ce poste : les séances se déroulent sur le bras simulé.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="112"/>
        <source>CANopen drives on the device file&apos;s CAN interface</source>
        <translation>Variateurs CANopen sur l’interface CAN du fichier d’appareil</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="114"/>
        <source>CANopen drives on %1</source>
        <translation>Variateurs CANopen sur %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="117"/>
        <source>built-in device configuration</source>
        <translation>configuration d’appareil intégrée</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="118"/>
        <source>device file %1</source>
        <translation>fichier d’appareil %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="121"/>
        <source>the device file&apos;s period</source>
        <translation>période du fichier d’appareil</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="122"/>
        <source>%1 ms period</source>
        <translation>période de %1 ms</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="130"/>
        <source>The CAN bus %1 does not open: %2. Check the interface (ip link) and the settings, then check again.</source>
        <translation>Le bus CAN %1 ne s’ouvre pas : %2. Vérifiez l’interface (ip link) et les paramètres, puis vérifiez à nouveau.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="136"/>
        <source>The bus cannot carry the session: %1</source>
        <translation>Le bus ne peut pas porter la séance : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="144"/>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="146"/>
        <source>bus load %1 % at %2 ms</source>
        <translation>charge du bus %1 % à %2 ms</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="151"/>
        <source>The robot is not ready (%1 of 3 drives found on %2): %3. Check the drives&apos; power, cabling and faults, then check again.</source>
        <translation>Le robot n’est pas prêt (%1 variateurs sur 3 trouvés sur %2) : %3. Vérifiez l’alimentation, le câblage et les défauts des variateurs, puis vérifiez à nouveau.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="157"/>
        <source>3 drives ready on %1, %2</source>
        <translation>3 variateurs prêts sur %1, %2</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="170"/>
        <source>node %1, %2</source>
        <translation>nœud %1, %2</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="173"/>
        <source>no device name</source>
        <translation>sans nom d’appareil</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="174"/>
        <source>identity: vendor %1, product %2, firmware %3, serial %4</source>
        <translation>identité : fabricant %1, produit %2, micrologiciel %3, numéro de série %4</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="177"/>
        <source>NMT %1; CiA 402: %2 (statusword %3)</source>
        <translation>NMT %1 ; CiA 402 : %2 (mot d’état %3)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="180"/>
        <source>limit switches: negative %1, positive %2; %3</source>
        <translation>fins de course : négative %1, positive %2 ; %3</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="183"/>
        <source>no fault</source>
        <translation>aucun défaut</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="187"/>
        <source>position referenced</source>
        <translation>position référencée</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="188"/>
        <source>position not referenced</source>
        <translation>position non référencée</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="189"/>
        <source>position referenced at the session&apos;s start (incremental encoder)</source>
        <translation>position référencée au début de la séance (codeur incrémental)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="209"/>
        <source>every drive is referenced since its power-on</source>
        <translation>chaque variateur est référencé depuis sa mise sous tension</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="210"/>
        <source>shoulder %1°, elbow %2°, wrist %3°</source>
        <translation>épaule %1°, coude %2°, poignet %3°</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="216"/>
        <source>%1 not referenced: referenced at Start at the confirmed reference pose (%2)</source>
        <translation>%1 non référencé(s) : référencé(s) au démarrage dans la pose de référence confirmée (%2)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="220"/>
        <source>%1 not referenced (incremental encoders): place the exoskeleton at its reference pose (%2) and confirm it above</source>
        <translation>%1 non référencé(s) (codeurs incrémentaux) : placez l’exosquelette dans sa pose de référence (%2) et confirmez-la ci-dessus</translation>
    </message>
    <message>
        <location filename="../app/gui/session/robot_precheck.cpp" line="231"/>
        <source>Reading the drive…</source>
        <translation>Lecture du variateur…</translation>
    </message>
</context>
<context>
    <name>ulel::app::SessionAlarmModel</name>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="129"/>
        <source>Safety trip</source>
        <translation>Arrêt de sécurité</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="131"/>
        <source>Spasm</source>
        <translation>Spasme</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="133"/>
        <source>Storage fault</source>
        <translation>Défaut d’enregistrement</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="135"/>
        <source>Timing</source>
        <translation>Temps réel</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="157"/>
        <source>%1 at %2 s: %3</source>
        <translation>%1 à %2 s : %3</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_alarms.cpp" line="158"/>
        <source>%1 (acknowledged)</source>
        <translation>%1 (acquittée)</translation>
    </message>
</context>
<context>
    <name>ulel::app::SessionDetailView</name>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="241"/>
        <source>Safety trip</source>
        <translation>Déclenchement de sécurité</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="245"/>
        <source>Alarm</source>
        <translation>Alarme</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="249"/>
        <source>Command</source>
        <translation>Commande</translation>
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
        <translation>Aucune statistique de cadencement n’a été enregistrée pour cette séance.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="279"/>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="279"/>
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="281"/>
        <source>Cycle latency p50 / p99 / p99.9 / max: %1 / %2 / %3 / %4 µs</source>
        <translation>Latence de cycle p50 / p99 / p99,9 / max : %1 / %2 / %3 / %4 µs</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="284"/>
        <source>Compute time p50 / p99 / max: %1 / %2 / %3 µs</source>
        <translation>Temps de calcul p50 / p99 / max : %1 / %2 / %3 µs</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="287"/>
        <source>Cycles: %1; overruns: %2</source>
        <translation>Cycles : %1 ; dépassements : %2</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="289"/>
        <source>Dropped telemetry samples: %1; dropped events: %2</source>
        <translation>Échantillons de télémétrie perdus : %1 ; événements perdus : %2</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="292"/>
        <source>Real-time scheduling: %1; memory locked: %2</source>
        <translation>Ordonnancement temps réel : %1 ; mémoire verrouillée : %2</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="296"/>
        <source>Reset zoom</source>
        <translation>Réinitialiser le zoom</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="297"/>
        <source>Export series CSV…</source>
        <translation>Exporter les séries en CSV…</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="298"/>
        <source>Drag a rectangle on a chart to zoom in; the time axis of the three charts follows.</source>
        <translation>Tracez un rectangle sur un graphique pour zoomer ; l’axe du temps des trois graphiques suit.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="299"/>
        <source>Events</source>
        <translation>Événements</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="300"/>
        <source>Timing</source>
        <translation>Cadencement</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="301"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="301"/>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="301"/>
        <source>Event</source>
        <translation>Événement</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="302"/>
        <source>Joint angle q (solid) and reference q_d (dashed), degrees</source>
        <translation>Angle articulaire q (trait plein) et consigne q_d (pointillés), degrés</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="303"/>
        <source>Torque command u (N·m)</source>
        <translation>Commande de couple u (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="303"/>
        <source>Estimated interaction torque τh (N·m)</source>
        <translation>Couple d’interaction estimé τh (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="308"/>
        <source>session time (s)</source>
        <translation>temps de séance (s)</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="311"/>
        <source>%1 reference</source>
        <translation>%1 consigne</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="315"/>
        <source>No session chosen: double-click a session in the sessions table.</source>
        <translation>Aucune séance choisie : double-cliquez sur une séance dans le tableau des séances.</translation>
    </message>
    <message>
        <location filename="../app/gui/review/session_detail_view.cpp" line="320"/>
        <source>Session %1 — %2 — %3 — %4, %5 — %6 stored samples</source>
        <translation>Séance %1 — %2 — %3 — %4, %5 — %6 échantillons enregistrés</translation>
    </message>
</context>
<context>
    <name>ulel::app::SessionPage</name>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="353"/>
        <source>Session</source>
        <translation>Séance</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="354"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="355"/>
        <source>Protocol</source>
        <translation>Protocole</translation>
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
        <translation>Bras simulé (formation, démonstration)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="359"/>
        <location filename="../app/gui/session/session_robot_panel.cpp" line="40"/>
        <source>The station&apos;s robot (CANopen drives)</source>
        <translation>Le robot du poste (variateurs CANopen)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="360"/>
        <source>An administrator sets the station&apos;s real robot in the settings.</source>
        <translation>Un administrateur définit le robot réel du poste dans les paramètres.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="361"/>
        <source>Real robot</source>
        <translation>Robot réel</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="363"/>
        <source>Set by an administrator in the settings.</source>
        <translation>Défini par un administrateur dans les paramètres.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="364"/>
        <source>Check the robot</source>
        <translation>Vérifier le robot</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="366"/>
        <source>Reads every drive (identity, NMT and CiA 402 state, limit switches, faults) without moving anything</source>
        <translation>Lit chaque variateur (identité, état NMT et CiA 402, fins de course, défauts) sans rien déplacer</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="367"/>
        <source>Checking the robot</source>
        <translation>Vérification du robot</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="368"/>
        <source>At the reference pose</source>
        <translation>Dans la pose de référence</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="370"/>
        <source>Tick when the exoskeleton stands at its reference pose: drives not yet referenced since their power-on are referenced there at Start (this session only)</source>
        <translation>Cochez quand l’exosquelette est dans sa pose de référence : les variateurs non référencés depuis leur mise sous tension y sont référencés au démarrage (pour cette séance seulement)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="372"/>
        <source>Simulated arm</source>
        <translation>Bras simulé</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="373"/>
        <source>The patient&apos;s height and mass</source>
        <translation>Taille et masse du patient</translation>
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
        <translation>Sans bras</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="378"/>
        <source>A or B (the thesis&apos;s subjects), the patient&apos;s height and mass, no arm, or height,mass such as 1.75,70</source>
        <translation>A ou B (les sujets de la thèse), la taille et la masse du patient, sans bras, ou taille,masse comme 1.75,70</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="380"/>
        <source>Spasticity (N·m·s/rad)</source>
        <translation>Spasticité (N·m·s/rad)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="381"/>
        <source>Stretch-reflex gain of the simulated arm above 0.3 rad/s; 0: none</source>
        <translation>Gain du réflexe d’étirement du bras simulé au-delà de 0,3 rad/s ; 0 : aucun</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="382"/>
        <source>Simulated spasms</source>
        <translation>Spasmes simulés</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="383"/>
        <source>e.g. 12:elbow:4 (s:joint:N·m[:s])</source>
        <translation>p. ex. 12:elbow:4 (s:articulation:N·m[:s])</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="385"/>
        <source>Spasms the simulated arm makes, separated by spaces: time s, joint, torque N·m, optionally duration s</source>
        <translation>Spasmes du bras simulé, séparés par des espaces : instant s, articulation, couple N·m, durée s facultative</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="387"/>
        <source>Pre-check</source>
        <translation>Vérifications préalables</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="388"/>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="389"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="390"/>
        <source>Resume</source>
        <translation>Reprendre</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="391"/>
        <source>Stop</source>
        <translation>Arrêter</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="392"/>
        <source>Controlled stop: the arm returns to the rest pose, then the brakes engage</source>
        <translation>Arrêt contrôlé : le bras revient en position de repos, puis les freins s’engagent</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="393"/>
        <source>EMERGENCY STOP (F12)</source>
        <translation>ARRÊT D’URGENCE (F12)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="394"/>
        <source>Zero torque and brakes at once, then the session stops. Shortcut: F12.</source>
        <translation>Couple nul et freins immédiatement, puis la séance s’arrête. Raccourci : F12.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="395"/>
        <source>Emergency stop</source>
        <translation>Arrêt d’urgence</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="396"/>
        <source>Alarms</source>
        <translation>Alarmes</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="397"/>
        <source>Acknowledge</source>
        <translation>Acquitter</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="398"/>
        <source>Acknowledge all</source>
        <translation>Tout acquitter</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="399"/>
        <source>Timing</source>
        <translation>Temps réel</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="400"/>
        <source>Outcome</source>
        <translation>Résultat</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="401"/>
        <source>Therapist&apos;s &amp;note on this session (in the progress report):</source>
        <translation>&amp;Note du thérapeute sur cette séance (dans le rapport de progression) :</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="402"/>
        <source>How the patient tolerated the exercise, pain, fatigue, what to change next time…</source>
        <translation>Tolérance de l’exercice, douleur, fatigue, ce qu’il faut changer la prochaine fois…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.cpp" line="403"/>
        <source>Save note</source>
        <translation>Enregistrer la note</translation>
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
        <translation>τh crête (N·m)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_setup_form.cpp" line="38"/>
        <source>The patients and protocols could not be read: %1</source>
        <translation>Impossible de lire les patients et les protocoles : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="49"/>
        <source>The station&apos;s robot settings: %1</source>
        <translation>Les paramètres du robot du poste : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="55"/>
        <source>Referencing</source>
        <translation>Référencement</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="68"/>
        <source>Simulated spasms: %1</source>
        <translation>Spasmes simulés : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="73"/>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="86"/>
        <source>Checking the database…</source>
        <translation>Vérification de la base de données…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="106"/>
        <source>Access</source>
        <translation>Accès</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="107"/>
        <source>Range</source>
        <translation>Amplitude</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="108"/>
        <source>Duration</source>
        <translation>Durée</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="112"/>
        <source>Database</source>
        <translation>Base de données</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="114"/>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="115"/>
        <source>NOT READY</source>
        <translation>PAS PRÊT</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="116"/>
        <source>checking</source>
        <translation>vérification</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="118"/>
        <source>%1 — %2: %3</source>
        <translation>%1 — %2 : %3</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck_panel.cpp" line="118"/>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="62"/>
        <source>The pre-check has not passed: the session cannot start.</source>
        <translation>Les vérifications préalables ont échoué : la séance ne peut pas démarrer.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="78"/>
        <source>Starting the robot: the drives are switched on with their brakes on; nothing moves yet.</source>
        <translation>Démarrage du robot : les variateurs sont mis sous tension, freins serrés ; rien ne bouge encore.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="79"/>
        <source>Preparing the session…</source>
        <translation>Préparation de la séance…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="116"/>
        <source>The session was not started: the therapist logged off while the robot started up.</source>
        <translation>La séance n’a pas été démarrée : le thérapeute s’est déconnecté pendant le démarrage du robot.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="96"/>
        <source>The robot is not ready: %1</source>
        <translation>Le robot n’est pas prêt : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="106"/>
        <source>The session could not be prepared: %1</source>
        <translation>La séance n’a pas pu être préparée : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="150"/>
        <source>unknown error</source>
        <translation>erreur inconnue</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/session/session_run_controls.cpp" line="216"/>
        <source>The display missed %n telemetry samples</source>
        <translation>
            <numerusform>L’affichage a manqué %n échantillon de télémétrie</numerusform>
            <numerusform>L’affichage a manqué %n échantillons de télémétrie</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="237"/>
        <source>Stopping the robot…</source>
        <translation>Arrêt du robot…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="238"/>
        <source>Saving the session…</source>
        <translation>Enregistrement de la séance…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="256"/>
        <source>The end of the session could not be stored: %1. The next start of the station marks it interrupted.</source>
        <translation>La fin de la séance n’a pas pu être enregistrée : %1. Le prochain démarrage de la station la marquera interrompue.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="32"/>
        <source>Completed</source>
        <translation>Terminée</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="35"/>
        <source>Stopped</source>
        <translation>Arrêtée</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="38"/>
        <source>Faulted</source>
        <translation>En défaut</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="56"/>
        <source>Session %1: %2 after %3 s.</source>
        <translation>Séance %1 : %2 après %3 s.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="57"/>
        <source>Reason: %1</source>
        <translation>Motif : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_outcome_view.cpp" line="85"/>
        <source>Saved at %1.</source>
        <translation>Enregistrée à %1.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="274"/>
        <source>The pre-check has not passed</source>
        <translation>Les vérifications préalables ont échoué</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="296"/>
        <source>Phase: %1</source>
        <translation>Phase : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="300"/>
        <source>Set %1 of %2, repetition %3 of %4 (%5)</source>
        <translation>Série %1 sur %2, répétition %3 sur %4 (%5)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="306"/>
        <source>Set %1 of %2, repetition %3 of %4</source>
        <translation>Série %1 sur %2, répétition %3 sur %4</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="308"/>
        <source>Set %1 of %2: rest</source>
        <translation>Série %1 sur %2 : repos</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="310"/>
        <source>Sets: %1, repetitions: %2</source>
        <translation>Séries : %1, répétitions : %2</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="312"/>
        <source>Time left: about %1 (min:s)</source>
        <translation>Temps restant : environ %1 (min:s)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="314"/>
        <source>Phase: session over</source>
        <translation>Phase : séance terminée</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="314"/>
        <source>Phase: no session</source>
        <translation>Phase : aucune séance</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="316"/>
        <source>Planned: %1 (min:s)</source>
        <translation>Prévu : %1 (min:s)</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/session/session_run_controls.cpp" line="321"/>
        <source>%n alarm(s) waiting for acknowledgement</source>
        <translation>
            <numerusform>%n alarme en attente d’acquittement</numerusform>
            <numerusform>%n alarmes en attente d’acquittement</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="322"/>
        <source>No alarm waiting</source>
        <translation>Aucune alarme en attente</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="328"/>
        <source>Display: %1 samples shown, %2 missed; events dropped: %3. Clock: %4.</source>
        <translation>Affichage : %1 échantillons affichés, %2 manqués ; événements perdus : %3. Horloge : %4.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="332"/>
        <source>real time (1 kHz)</source>
        <translation>temps réel (1 kHz)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="332"/>
        <source>lockstep (test)</source>
        <translation>pas à pas (test)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="335"/>
        <source>%1 cycles, %2 overruns; wake-up latency p99 %3 µs, max %4 µs; compute p50 %5 µs, max %6 µs; telemetry samples dropped: %7, events dropped: %8; display samples shown: %9.</source>
        <translation>%1 cycles, %2 dépassements ; latence de réveil p99 %3 µs, max %4 µs ; calcul p50 %5 µs, max %6 µs ; échantillons de télémétrie perdus : %7, événements perdus : %8 ; échantillons affichés : %9.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_run_controls.cpp" line="345"/>
        <source>No session yet.</source>
        <translation>Pas encore de séance.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page_tour.cpp" line="88"/>
        <source>Tolerated the exercise well; no pain reported. Slight fatigue in the last set.</source>
        <translation>Exercice bien toléré ; aucune douleur signalée. Légère fatigue lors de la dernière série.</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_page.hpp" line="78"/>
        <source>Run session</source>
        <translation>Séance</translation>
    </message>
</context>
<context>
    <name>ulel::app::SessionPreCheck</name>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="31"/>
        <source>Not checked: see above</source>
        <translation>Non vérifié : voir ci-dessus</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="34"/>
        <source>Nobody is logged in</source>
        <translation>Personne n’est connecté</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="38"/>
        <source>%1 may run sessions</source>
        <translation>%1 peut conduire des séances</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="48"/>
        <source>Choose a patient</source>
        <translation>Choisissez un patient</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="49"/>
        <source>Choose a protocol</source>
        <translation>Choisissez un protocole</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="77"/>
        <source>Within the device&apos;s range and the range prescribed for %1</source>
        <translation>Dans l’amplitude de l’appareil et dans celle prescrite pour %1</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="91"/>
        <source>About %1 (min:s): ramp-in %2 s, exercise %3 s, ramp-out %4 s</source>
        <translation>Environ %1 (min:s) : approche %2 s, exercice %3 s, retour %4 s</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="111"/>
        <source>Checking the robot on %1…</source>
        <translation>Vérification du robot sur %1…</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="123"/>
        <source>Simulated arm ready (%1 m, %2 kg)</source>
        <translation>Bras simulé prêt (%1 m, %2 kg)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="126"/>
        <source>Simulated robot ready (no arm)</source>
        <translation>Robot simulé prêt (sans bras)</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="155"/>
        <source>Database sound and writable</source>
        <translation>Base de données saine et accessible en écriture</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="156"/>
        <source>Database not usable: %1</source>
        <translation>Base de données inutilisable : %1</translation>
    </message>
</context>
<context>
    <name>ulel::app::SessionsTableModel</name>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="44"/>
        <source>Withheld: %1</source>
        <translation>Non retenu : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="105"/>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="107"/>
        <source>Protocol</source>
        <translation>Protocole</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="109"/>
        <source>Therapist</source>
        <translation>Thérapeute</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="111"/>
        <source>Status</source>
        <translation>Statut</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="113"/>
        <source>Duration</source>
        <translation>Durée</translation>
    </message>
    <message>
        <location filename="../app/gui/review/sessions_table_model.cpp" line="115"/>
        <source>Samples</source>
        <translation>Échantillons</translation>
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
        <translation>Paramètres</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="155"/>
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="156"/>
        <source>Automatic log-off after inactivity</source>
        <translation>Déconnexion automatique après inactivité</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="157"/>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="158"/>
        <source>Recording rate of the stored series</source>
        <translation>Fréquence d&apos;enregistrement des séries stockées</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="159"/>
        <source>100 Hz (every 10th control cycle)</source>
        <translation>100 Hz (un cycle de commande sur 10)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="160"/>
        <source>1000 Hz (every control cycle, lossless)</source>
        <translation>1000 Hz (chaque cycle de commande, sans perte)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="161"/>
        <source>Units</source>
        <translation>Unités</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="163"/>
        <source>Angles in degrees (°), speeds in degrees per second (°/s), torques in N·m. Fixed: the station computes in SI units and always shows degrees.</source>
        <translation>Angles en degrés (°), vitesses en degrés par seconde (°/s), couples en N·m. Fixe : le poste calcule en unités SI et affiche toujours des degrés.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="166"/>
        <source>Changes apply at once and are kept for your user account on this computer. The log-off never happens while a session runs.</source>
        <translation>Les modifications s&apos;appliquent immédiatement et sont conservées pour votre compte utilisateur sur cet ordinateur. La déconnexion n&apos;a jamais lieu pendant une séance.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="168"/>
        <source>Clinic (the header of every progress report)</source>
        <translation>Établissement (l’en-tête de chaque rapport de progression)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="169"/>
        <source>Clinic name</source>
        <translation>Nom de l’établissement</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="170"/>
        <source>Address and phone</source>
        <translation>Adresse et téléphone</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="171"/>
        <source>e.g. Rehabilitation Centre Saint-Jacques</source>
        <translation>p. ex. Centre de rééducation Saint-Jacques</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="172"/>
        <source>one line, e.g. 12 rue des Lilas, Lyon · 04 72 00 00 00</source>
        <translation>une ligne, p. ex. 12 rue des Lilas, Lyon · 04 72 00 00 00</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="173"/>
        <source>Save clinic</source>
        <translation>Enregistrer l’établissement</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="175"/>
        <source>Kept in the station&apos;s database: the PDF reports of every user, and of &apos;ulel report --pdf&apos;, show it.</source>
        <translation>Conservé dans la base de données du poste : les rapports PDF de chaque utilisateur, et ceux de « ulel report --pdf », l’affichent.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="177"/>
        <source>Only an administrator can change the clinic.</source>
        <translation>Seul un administrateur peut modifier l’établissement.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="178"/>
        <source>Robot of this station</source>
        <translation>Robot de ce poste</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="179"/>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="180"/>
        <source>Simulated arm only (no real robot)</source>
        <translation>Bras simulé seulement (pas de robot réel)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="181"/>
        <source>CANopen drives on a CAN interface</source>
        <translation>Variateurs CANopen sur une interface CAN</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="182"/>
        <source>CAN interface</source>
        <translation>Interface CAN</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="183"/>
        <source>e.g. can0 (empty: the device file&apos;s, else can0)</source>
        <translation>p. ex. can0 (vide : celle du fichier d’appareil, sinon can0)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="184"/>
        <source>Device configuration file</source>
        <translation>Fichier de configuration d’appareil</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="185"/>
        <source>e.g. /etc/ulel/device-config.json (empty: the built-in default)</source>
        <translation>p. ex. /etc/ulel/device-config.json (vide : la configuration intégrée)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="186"/>
        <source>Control period</source>
        <translation>Période de commande</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="187"/>
        <source>The device file&apos;s (else 1 ms)</source>
        <translation>Celle du fichier d’appareil (sinon 1 ms)</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="189"/>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="190"/>
        <source>Save robot</source>
        <translation>Enregistrer le robot</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="192"/>
        <source>Not while a session runs.</source>
        <translation>Pas pendant une séance.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="194"/>
        <source>Checked as a session uses it, then kept on this computer. The Run-session screen offers it and checks the drives before every session.</source>
        <translation>Vérifié comme une séance l’utilise, puis conservé sur cet ordinateur. L’écran Séance le propose et vérifie les variateurs avant chaque séance.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="196"/>
        <source>Only an administrator can change the station&apos;s robot.</source>
        <translation>Seul un administrateur peut changer le robot du poste.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="258"/>
        <source>Checking the device file and saving…</source>
        <translation>Vérification du fichier d’appareil et enregistrement…</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="265"/>
        <source>Not saved: %1</source>
        <translation>Non enregistré : %1</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="285"/>
        <source>unexpected error</source>
        <translation>erreur inattendue</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="298"/>
        <source>Saved: %1. The device file is approved: therapists may run sessions on it. After any change to the file, save it here again.</source>
        <translation>Enregistré : %1. Le fichier d’appareil est approuvé : les thérapeutes peuvent mener des séances avec lui. Après toute modification du fichier, enregistrez-le à nouveau ici.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="302"/>
        <source>Saved: %1.</source>
        <translation>Enregistré : %1.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="303"/>
        <source>Saved: sessions on this station run on the simulated arm only.</source>
        <translation>Enregistré : les séances de ce poste se déroulent sur le bras simulé seulement.</translation>
    </message>
    <message>
        <location filename="../app/gui/shell/settings_page.cpp" line="340"/>
        <source>Saved: the reports are headed “%1”.</source>
        <translation>Enregistré : les rapports portent l’en-tête « %1 ».</translation>
    </message>
</context>
<context>
    <name>ulel::app::UnsavedBanner</name>
    <message>
        <location filename="../app/gui/unsaved_banner.cpp" line="74"/>
        <source>Unsaved changes: %1. Save them, discard them, or keep editing?</source>
        <translation>Modifications non enregistrées : %1. Les enregistrer, les abandonner ou continuer la saisie ?</translation>
    </message>
    <message>
        <location filename="../app/gui/unsaved_banner.cpp" line="75"/>
        <source>Save</source>
        <translation>Enregistrer</translation>
    </message>
    <message>
        <location filename="../app/gui/unsaved_banner.cpp" line="76"/>
        <source>Discard</source>
        <translation>Abandonner</translation>
    </message>
    <message>
        <location filename="../app/gui/unsaved_banner.cpp" line="77"/>
        <source>Keep editing</source>
        <translation>Continuer la saisie</translation>
    </message>
</context>
<context>
    <name>ulel::cli</name>
    <message>
        <location filename="../app/main.cpp" line="181"/>
        <location filename="../app/main.cpp" line="185"/>
        <location filename="../app/main.cpp" line="190"/>
        <source>ulel %1: error: %2</source>
        <translation>ulel %1 : erreur : %2</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="59"/>
        <source>List the audit trail, oldest first (admins only).</source>
        <translation>Liste le journal d&apos;audit, du plus ancien au plus récent (administrateurs uniquement).</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="60"/>
        <source>Only entries at or after this UTC date or time (YYYY-MM-DD[THH:MM...]).</source>
        <translation>Seulement les entrées à partir de cette date ou heure UTC (AAAA-MM-JJ[THH:MM...]).</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="61"/>
        <location filename="../app/cli/audit_command.cpp" line="88"/>
        <source>Only entries by this account.</source>
        <translation>Seulement les entrées de ce compte.</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="63"/>
        <source>Print JSON: a list of objects with &quot;id&quot;, &quot;at&quot;, &quot;actor&quot;, &quot;action&quot;, &quot;subject&quot;, ...</source>
        <translation>Affiche du JSON : une liste d&apos;objets avec &quot;id&quot;, &quot;at&quot;, &quot;actor&quot;, &quot;action&quot;, &quot;subject&quot;, ...</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="68"/>
        <source>no audit entries
</source>
        <translation>aucune entrée d&apos;audit
</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="84"/>
        <source>Export the audit trail as CSV (admins only): id, at, actor, therapist_id, action, subject, details,
prev_hash, hash. Prints the chain&apos;s head hash: keep it to check the trail later.</source>
        <translation>Exporte le journal d&apos;audit en CSV (administrateurs uniquement) : id, at, actor, therapist_id, action, subject, details,
prev_hash, hash. Affiche l&apos;empreinte de tête de la chaîne : conservez-la pour vérifier le journal plus tard.</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="86"/>
        <source>The CSV file to write.</source>
        <translation>Le fichier CSV à écrire.</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="87"/>
        <source>Only entries at or after this UTC date or time.</source>
        <translation>Seulement les entrées à partir de cette date ou heure UTC.</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="90"/>
        <source>--out FILE is required</source>
        <translation>--out FICHIER est obligatoire</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="109"/>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>impossible d&apos;écrire « %1 » : %2</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/cli/audit_command.cpp" line="112"/>
        <source>exported %n entries to %1; chain head %2 (%3 entries)
</source>
        <translation>
            <numerusform>%n entrée exportée vers %1 ; tête de chaîne %2 (%3 entrées)
</numerusform>
            <numerusform>%n entrées exportées vers %1 ; tête de chaîne %2 (%3 entrées)
</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="120"/>
        <source>Recompute the audit trail&apos;s hash chain (admins only). Exit 0 if intact; 3 if rows were edited,
inserted or deleted, each listed.</source>
        <translation>Recalcule la chaîne d&apos;empreintes du journal d&apos;audit (administrateurs uniquement). Code de sortie 0 s&apos;il est intact ; 3 si des lignes
ont été modifiées, insérées ou supprimées, chacune listée.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/cli/audit_command.cpp" line="126"/>
        <source>audit trail intact: %n entries, chain head %1
</source>
        <translation>
            <numerusform>journal d&apos;audit intact : %n entrée, tête de chaîne %1
</numerusform>
            <numerusform>journal d&apos;audit intact : %n entrées, tête de chaîne %1
</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../app/cli/audit_command.cpp" line="130"/>
        <source>audit trail TAMPERED: %n problem(s) in %1 entries
</source>
        <translation>
            <numerusform>journal d&apos;audit FALSIFIÉ : %n problème sur %1 entrées
</numerusform>
            <numerusform>journal d&apos;audit FALSIFIÉ : %n problèmes sur %1 entrées
</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="133"/>
        <source>  %1 at row %2: %3
</source>
        <translation>  %1 à la ligne %2 : %3
</translation>
    </message>
    <message>
        <location filename="../app/cli/audit_command.cpp" line="143"/>
        <source>usage: ulel audit list|export|verify [options]</source>
        <translation>utilisation : ulel audit list|export|verify [options]</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="57"/>
        <source>%1 (see &apos;%2 --help&apos;)</source>
        <translation>%1 (voir « %2 --help »)</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="73"/>
        <source>unknown %1 command &apos;%2&apos;; %3</source>
        <translation>commande %1 inconnue « %2 » ; %3</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="81"/>
        <source>--%1 expects a number, got &apos;%2&apos;</source>
        <translation>--%1 attend un nombre, reçu « %2 »</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="88"/>
        <source>--%1 expects an integer, got &apos;%2&apos;</source>
        <translation>--%1 attend un entier, reçu « %2 »</translation>
    </message>
    <message>
        <location filename="../app/cli/cli_support.cpp" line="96"/>
        <source>--%1 expects three comma-separated numbers (shoulder,elbow,wrist), got &apos;%2&apos;</source>
        <translation>--%1 attend trois nombres séparés par des virgules (épaule,coude,poignet), reçu « %2 »</translation>
    </message>
    <message>
        <location filename="../app/cli/database_option.cpp" line="31"/>
        <source>ulel: session %1 was cut short and is now marked interrupted
</source>
        <translation>ulel : la séance %1 a été interrompue et est désormais marquée comme interrompue
</translation>
    </message>
    <message>
        <location filename="../app/cli/database_option.cpp" line="13"/>
        <source>Database file (default: %1).</source>
        <translation>Fichier de base de données (par défaut : %1).</translation>
    </message>
    <message>
        <location filename="../app/cli/database_option.cpp" line="23"/>
        <source>there is no database at &apos;%1&apos; (it is created by a command that adds data: %2)</source>
        <translation>il n&apos;y a pas de base de données à « %1 » (elle est créée par une commande qui ajoute des données : %2)</translation>
    </message>
    <message>
        <location filename="../app/cli/demo_command.cpp" line="26"/>
        <source>Demo: create the patient DEMO-1 and the protocol demo-elbow if missing, run one simulated session
(real-time paced unless --lockstep) and print the progress report.</source>
        <translation>Démonstration : crée le patient DEMO-1 et le protocole demo-elbow s&apos;ils manquent, exécute une séance simulée
(au rythme réel sauf avec --lockstep) et affiche le rapport d&apos;évolution.</translation>
    </message>
    <message>
        <location filename="../app/cli/demo_command.cpp" line="30"/>
        <source>Run the session as fast as possible instead of in real time.</source>
        <translation>Exécute la séance aussi vite que possible au lieu du temps réel.</translation>
    </message>
    <message>
        <location filename="../app/cli/demo_command.cpp" line="42"/>
        <source>this database has no accounts yet: the demo runs as &apos;demo&apos; without --user</source>
        <translation>cette base de données n&apos;a pas encore de compte : la démonstration s&apos;exécute en tant que « demo » sans --user</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="39"/>
        <source>node %1: %2, %3, brake %4, joint torque %5 N·m (motor or brake), set-point %6
</source>
        <translation>nœud %1 : %2, %3, frein %4, couple articulaire %5 N·m (moteur ou frein), consigne %6
</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="43"/>
        <source>engaged</source>
        <comment>brake</comment>
        <translation>serré</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="43"/>
        <source>released</source>
        <comment>brake</comment>
        <translation>desserré</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="60"/>
        <source>injected %1 on node %2
</source>
        <translation>%1 injecté sur le nœud %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="64"/>
        <source>ulel drives: %1
</source>
        <translation>ulel drives : %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="72"/>
        <source>--nodes: expected three node ids, e.g. 1,2,3</source>
        <translation>--nodes : trois identifiants de nœud attendus, par exemple 1,2,3</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="77"/>
        <source>--nodes: node id %1 is outside 1..127</source>
        <translation>--nodes : l&apos;identifiant de nœud %1 est hors de 1..127</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="80"/>
        <source>--nodes: node id %1 appears twice</source>
        <translation>--nodes : l&apos;identifiant de nœud %1 apparaît deux fois</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="90"/>
        <source>ulel drives simulate: answer as three maxon EPOS4 (cyclic synchronous torque) or EPOS2 (current mode)
drives (CiA 301/402)
on a CAN interface, with the simulated plant behind them. Each SYNC advances the plant by one
period. Runs until SIGINT/SIGTERM or --duration-s.</source>
        <translation>ulel drives simulate : répond comme trois variateurs maxon EPOS4 (couple synchrone cyclique) ou EPOS2 (mode courant)
(CiA 301/402)
sur une interface CAN, avec le procédé simulé derrière eux. Chaque SYNC fait avancer le procédé d&apos;une
période. S&apos;exécute jusqu&apos;à SIGINT/SIGTERM ou --duration-s.</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="95"/>
        <source>The action (simulate).</source>
        <translation>L&apos;action (simulate).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="96"/>
        <location filename="../app/cli/hardware_command.cpp" line="36"/>
        <source>CAN interface (can0, vcan0).</source>
        <translation>Interface CAN (can0, vcan0).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="97"/>
        <location filename="../app/cli/hardware_command.cpp" line="37"/>
        <source>Node ids of the shoulder, elbow and wrist drives.</source>
        <translation>Identifiants de nœud des variateurs de l&apos;épaule, du coude et du poignet.</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="98"/>
        <source>The master&apos;s SYNC period, ms (the plant&apos;s step).</source>
        <translation>La période SYNC du maître, ms (le pas du procédé).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="99"/>
        <source>Node id of the master&apos;s heartbeat.</source>
        <translation>Identifiant de nœud du heartbeat du maître.</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="100"/>
        <source>Heartbeat period 0x1017 after a reset, ms (0: off until the master sets it).</source>
        <translation>Période de heartbeat 0x1017 après une réinitialisation, ms (0 : désactivé jusqu&apos;à ce que le maître la règle).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="102"/>
        <source>Stop after this many seconds (0: until a signal).</source>
        <translation>S&apos;arrête après ce nombre de secondes (0 : jusqu&apos;à un signal).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="103"/>
        <location filename="../app/cli/session_command.cpp" line="57"/>
        <location filename="../app/cli/simulate_command.cpp" line="89"/>
        <source>Device configuration file (JSON).</source>
        <translation>Fichier de configuration de l&apos;appareil (JSON).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="106"/>
        <source>Drive profile: epos4 (cyclic synchronous torque, 0x6071) or epos2 (maxon current mode -3, 0x2030 mA), for all three drives or per drive (e.g. epos2,epos2,epos4).</source>
        <translation>Profil de variateur : epos4 (couple synchrone cyclique, 0x6071) ou epos2 (mode courant maxon -3, 0x2030 mA), pour les trois variateurs ou par variateur (par exemple epos2,epos2,epos4).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="110"/>
        <source>Simulated arm behind the drives: none, A, B or H,M (height m, mass kg).</source>
        <translation>Bras simulé derrière les variateurs : none, A, B ou H,M (taille en m, masse en kg).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="111"/>
        <source>Spastic stretch-reflex gain of the simulated arm, N·m·s/rad.</source>
        <translation>Gain du réflexe d&apos;étirement spastique du bras simulé, N·m·s/rad.</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="114"/>
        <source>Inject a failure AT_S seconds after the start: heartbeat-loss, emcy, fault, bus-off, tpdo-missing, tpdo-late, tx-stall, sdo-abort, homing-error or clear, on NODE (default: the first). Repeatable. The same KIND[:NODE] on a stdin line injects it at once; `status` prints the drives.</source>
        <translation>Injecte une défaillance AT_S secondes après le démarrage : heartbeat-loss, emcy, fault, bus-off, tpdo-missing, tpdo-late, tx-stall, sdo-abort, homing-error ou clear, sur NŒUD (par défaut : le premier). Répétable. Le même KIND[:NŒUD] sur une ligne de l&apos;entrée standard l&apos;injecte aussitôt ; `status` affiche les variateurs.</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="120"/>
        <source>Step on the SYNC clock: one period per SYNC while SYNCs arrive (heartbeats, transitions and --fail times then follow the master&apos;s cycles: for `ulel session run --backend canopen --sync-clock-drives`).</source>
        <translation>Avancer à l&apos;horloge SYNC : une période par SYNC tant que des SYNC arrivent (les heartbeats, les transitions et les instants de --fail suivent alors les cycles du maître : pour `ulel session run --backend canopen --sync-clock-drives`).</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="125"/>
        <source>expected: ulel drives simulate ...</source>
        <translation>attendu : ulel drives simulate ...</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="126"/>
        <location filename="../app/cli/hardware_command.cpp" line="44"/>
        <source>--interface is required</source>
        <translation>--interface est obligatoire</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="133"/>
        <source>--profile: expected epos4, epos2 or three of them</source>
        <translation>--profile : epos4, epos2 ou trois d&apos;entre eux attendus</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="138"/>
        <source>--profile: &apos;%1&apos; is neither epos4 nor epos2</source>
        <translation>--profile : « %1 » n&apos;est ni epos4 ni epos2</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="145"/>
        <location filename="../app/cli/hardware_command.cpp" line="48"/>
        <source>--period-ms must be within 1..100</source>
        <translation>--period-ms doit être compris entre 1 et 100</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="157"/>
        <location filename="../app/cli/simulate_command.cpp" line="113"/>
        <source>--subject: %1</source>
        <translation>--subject : %1</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="162"/>
        <source>--spasticity must be a positive gain in N·m·s/rad</source>
        <translation>--spasticity doit être un gain positif en N·m·s/rad</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="164"/>
        <source>--spasticity needs a simulated arm (--subject A, B or H,M)</source>
        <translation>--spasticity nécessite un bras simulé (--subject A, B ou H,M)</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="172"/>
        <source>--fail: %1</source>
        <translation>--fail : %1</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="178"/>
        <source>--master-node must be within 1..127</source>
        <translation>--master-node doit être compris entre 1 et 127</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="181"/>
        <source>--heartbeat-ms must be within 0..65535</source>
        <translation>--heartbeat-ms doit être compris entre 0 et 65535</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="185"/>
        <source>--duration-s must not be negative</source>
        <translation>--duration-s ne doit pas être négatif</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="198"/>
        <source>simulated drives (%6,%7,%8) on %1: nodes %2,%3,%4, plant period %5 ms
</source>
        <translation>variateurs simulés (%6,%7,%8) sur %1 : nœuds %2,%3,%4, période du procédé %5 ms
</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="232"/>
        <source>t = %1 s: injected %2 on node %3
</source>
        <translation>t = %1 s : %2 injecté sur le nœud %3
</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="243"/>
        <source> node %1: %2, %3;</source>
        <translation> nœud %1 : %2, %3 ;</translation>
    </message>
    <message>
        <location filename="../app/cli/drives_command.cpp" line="249"/>
        <source>stopped: %1 SYNC, %2 TPDO, %3 RPDO, %4 heartbeats, %5 EMCY, %6 master heartbeat timeouts;%7
</source>
        <translation>arrêté : %1 SYNC, %2 TPDO, %3 RPDO, %4 heartbeats, %5 EMCY, %6 pertes du heartbeat du maître ;%7
</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="16"/>
        <source>Reproduce the thesis&apos;s results in lockstep simulation and print each table beside the
thesis&apos;s numbers: E1 (Table 3.1, adaptive control), E2 (Table 4.1, AITSMC), E3 (§5.6, observers).</source>
        <translation>Reproduit les résultats de la thèse en simulation pas à pas et affiche chaque tableau à côté des
valeurs de la thèse : E1 (tableau 3.1, commande adaptative), E2 (tableau 4.1, AITSMC), E3 (§5.6, observateurs).</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="19"/>
        <source>Which experiments: thesis.</source>
        <translation>Quelles expériences : thesis.</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="20"/>
        <source>Print JSON (keys E2, ...) instead of tables.</source>
        <translation>Affiche du JSON (clés E2, ...) au lieu de tableaux.</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="21"/>
        <source>Also draw PNG plots into DIR (created if missing).</source>
        <translation>Trace aussi des graphiques PNG dans RÉP (créé s&apos;il manque).</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="22"/>
        <source>Run only these experiments, comma-separated (E1, E2, E3).</source>
        <translation>N&apos;exécute que ces expériences, séparées par des virgules (E1, E2, E3).</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="25"/>
        <source>expected exactly one suite: thesis</source>
        <translation>une seule série attendue : thesis</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="29"/>
        <source>unknown experiment &apos;%1&apos; in --only (valid: E1, E2, E3)</source>
        <translation>expérience inconnue « %1 » dans --only (valides : E1, E2, E3)</translation>
    </message>
    <message>
        <location filename="../app/cli/experiments_command.cpp" line="34"/>
        <source>cannot create plot directory &apos;%1&apos;</source>
        <translation>impossible de créer le répertoire des graphiques « %1 »</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="28"/>
        <source>The therapist&apos;s station: log in, patients, protocols, sessions with live plots and the emergency stop
(F12), progress review and PDF reports. Needs a display (or QT_QPA_PLATFORM=offscreen).</source>
        <translation>Le poste du kinésithérapeute : connexion, patients, protocoles, séances avec courbes en direct et arrêt d&apos;urgence
(F12), suivi de l&apos;évolution et rapports PDF. Nécessite un affichage (ou QT_QPA_PLATFORM=offscreen).</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="33"/>
        <source>Offscreen tour for documentation: in a scratch database of its own (demo clinic, accounts with
random passwords) shoot every screen as DIR/&lt;screen&gt;.png, run one session, write the PDF report.</source>
        <translation>Visite hors écran pour la documentation : dans une base de données temporaire qui lui est propre (clinique de démonstration, comptes aux
mots de passe aléatoires), capture chaque écran en DIR/&lt;écran&gt;.png, exécute une séance et écrit le rapport PDF.</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="38"/>
        <source>On a new database, add the demo clinic first (patients, the example protocols, past sessions).
Without a display, run the headless demo session instead (ulel demo).</source>
        <translation>Sur une nouvelle base de données, ajouter d&apos;abord la clinique de démonstration (patients, protocoles d&apos;exemple, séances passées).
Sans affichage, exécuter plutôt la séance de démonstration sans interface (ulel demo).</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="45"/>
        <source>no display: set DISPLAY (or WAYLAND_DISPLAY), or QT_QPA_PLATFORM=offscreen</source>
        <translation>aucun affichage : définissez DISPLAY (ou WAYLAND_DISPLAY), ou QT_QPA_PLATFORM=offscreen</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="46"/>
        <source>ulel gui: no display; running the demo session headless instead (ulel demo)</source>
        <translation>ulel gui : aucun affichage ; la séance de démonstration s&apos;exécute sans interface (ulel demo)</translation>
    </message>
    <message>
        <location filename="../app/cli/gui_command.cpp" line="56"/>
        <source>--tour uses a scratch database of its own: leave out --db</source>
        <translation>--tour utilise une base de données temporaire qui lui est propre : retirez --db</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="83"/>
        <source>ulel gui: added the demo clinic (%1 patients, %2 protocols, %3 sessions)</source>
        <translation>ulel gui : clinique de démonstration ajoutée (%1 patients, %2 protocoles, %3 séances)</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="35"/>
        <source>The action (check).</source>
        <translation>L&apos;action (check).</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="38"/>
        <source>Control period for the bus-load figure, ms.</source>
        <translation>Période de commande pour le calcul de la charge du bus, ms.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="39"/>
        <source>Bit rate, bit/s.</source>
        <translation>Débit, bit/s.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="40"/>
        <source>SDO timeout per transfer, ms.</source>
        <translation>Délai d&apos;attente SDO par transfert, ms.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="43"/>
        <source>expected: ulel hardware check ...</source>
        <translation>attendu : ulel hardware check ...</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="51"/>
        <source>--bitrate must be within 10000..1000000</source>
        <translation>--bitrate doit être compris entre 10000 et 1000000</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="54"/>
        <source>--timeout-ms must be within 1..10000</source>
        <translation>--timeout-ms doit être compris entre 1 et 10000</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="66"/>
        <source>node %1: not found (%2)
</source>
        <translation>nœud %1 : introuvable (%2)
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="70"/>
        <source>node %1: %2
</source>
        <translation>nœud %1 : %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="72"/>
        <source>(no 0x1008)</source>
        <translation>(pas de 0x1008)</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="73"/>
        <source>  device type %1 (%2)
</source>
        <translation>  type d&apos;appareil %1 (%2)
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="75"/>
        <source>CiA 402 drive</source>
        <translation>variateur CiA 402</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="75"/>
        <source>not a CiA 402 drive</source>
        <translation>pas un variateur CiA 402</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="76"/>
        <source>  identity: vendor %1, product %2, revision (firmware) %3, serial %4
</source>
        <translation>  identité : fabricant %1, produit %2, révision (micrologiciel) %3, numéro de série %4
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="78"/>
        <source>  NMT state: %1
</source>
        <translation>  état NMT : %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="80"/>
        <source>unknown (heartbeat off, 0x1017 = 0)</source>
        <translation>inconnu (heartbeat désactivé, 0x1017 = 0)</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="81"/>
        <source>unknown (no heartbeat)</source>
        <translation>inconnu (pas de heartbeat)</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="82"/>
        <source>  CiA 402 state: %1 (statusword %2)
</source>
        <translation>  état CiA 402 : %1 (mot d&apos;état %2)
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="83"/>
        <location filename="../app/cli/hardware_command.cpp" line="89"/>
        <source>unknown</source>
        <translation>inconnu</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="86"/>
        <source>  fault: %1 %2
</source>
        <translation>  défaut : %1 %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="91"/>
        <source>  limit switches: negative %1, positive %2
</source>
        <translation>  fins de course : négatif %1, positif %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="94"/>
        <source>  position: referenced
</source>
        <translation>  position : référencée
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="95"/>
        <source>  position: not referenced (incremental encoder: `ulel hardware reference --confirm-pose`)
</source>
        <translation>  position : non référencée (codeur incrémental : `ulel hardware reference --confirm-pose`)
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="89"/>
        <source>pressed</source>
        <comment>switch</comment>
        <translation>appuyé</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="30"/>
        <source>ulel hardware check: list the CANopen drives on a CAN interface (identity, NMT and CiA 402 state,
fault, limit switches, referencing) and the bus load of the cyclic exchange. Reads only.
ulel hardware reference --confirm-pose: reference the drives at the device&apos;s reference pose
(see `ulel hardware reference --help`).</source>
        <translation>ulel hardware check : liste les variateurs CANopen d&apos;une interface CAN (identité, état NMT et CiA 402,
défaut, fins de course, référencement) et la charge du bus de l&apos;échange cyclique. Lecture seule.
ulel hardware reference --confirm-pose : référence les variateurs à la pose de référence du dispositif
(voir `ulel hardware reference --help`).</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="89"/>
        <source>released</source>
        <comment>switch</comment>
        <translation>relâché</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="103"/>
        <source>bus load at %1 ms, %2 bit/s: %3 % worst case (%4 bits per cycle)%5
</source>
        <translation>charge du bus à %1 ms, %2 bit/s : %3 % au pire (%4 bits par cycle)%5
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_command.cpp" line="109"/>
        <source>%1 of 3 drives found
</source>
        <translation>%1 variateurs sur 3 trouvés
</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="19"/>
        <source>Identify the base parameters chi on the simulated plant (true parameters = CAD perturbed by
--perturbation): online, the estimator of eq. 3.3; ls, friction from constant-velocity sweeps
(eqs. 2.25-2.26) and inertial parameters by bounded least squares around the CAD values.
Prints chi-hat, the relative torque error ||tau - W chi-hat|| / ||tau|| and each parameter&apos;s error.</source>
        <translation>Identifie les paramètres de base chi sur le procédé simulé (vrais paramètres = CAO perturbée par
--perturbation) : online, l&apos;estimateur de l&apos;éq. 3.3 ; ls, frottements par balayages à vitesse constante
(éq. 2.25-2.26) et paramètres inertiels par moindres carrés bornés autour des valeurs de CAO.
Affiche chi-hat, l&apos;erreur relative de couple ||tau - W chi-hat|| / ||tau|| et l&apos;erreur de chaque paramètre.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="24"/>
        <source>online or ls.</source>
        <translation>online ou ls.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="25"/>
        <source>Simulated arm: none, A, B or H,M.</source>
        <translation>Bras simulé : none, A, B ou H,M.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="26"/>
        <source>Position noise SNR, dB; &apos;none&apos; for no noise.</source>
        <translation>RSB du bruit de position, dB ; « none » pour aucun bruit.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="27"/>
        <source>Relative 1-sigma perturbation of the plant&apos;s parameters.</source>
        <translation>Perturbation relative (1 sigma) des paramètres du procédé.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="28"/>
        <source>Exciting run, s.</source>
        <translation>Durée de l&apos;essai excitant, s.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="29"/>
        <source>Seed.</source>
        <translation>Graine.</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="30"/>
        <source>Save the identified device configuration to FILE (refused if not physical).</source>
        <translation>Enregistre la configuration d&apos;appareil identifiée dans FICHIER (refusé si elle n&apos;est pas physique).</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="31"/>
        <location filename="../app/cli/patient_command.cpp" line="141"/>
        <source>Print JSON.</source>
        <translation>Affiche du JSON.</translation>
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
        <translation>--seed ne doit pas être négatif</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="54"/>
        <source>the identification cannot run: %1</source>
        <translation>l&apos;identification ne peut pas s&apos;exécuter : %1</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="61"/>
        <source>the estimate is not a physical device configuration: %1</source>
        <translation>l&apos;estimation n&apos;est pas une configuration d&apos;appareil physique : %1</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="88"/>
        <source>Identification (%1) on the simulated plant, %2 s, SNR %3

%4 %5 %6 %7
</source>
        <translation>Identification (%1) sur le procédé simulé, %2 s, RSB %3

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
        <translation>aucun</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="92"/>
        <source>parameter</source>
        <translation>paramètre</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="93"/>
        <source>estimated</source>
        <translation>estimé</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="94"/>
        <source>true</source>
        <translation>vrai</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="95"/>
        <source>error %</source>
        <translation>erreur %</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="103"/>
        <source>
relative torque error ||tau - W chi-hat|| / ||tau|| = %1 % (with the true chi: %2 %)
</source>
        <translation>
erreur relative de couple ||tau - W chi-hat|| / ||tau|| = %1 % (avec le vrai chi : %2 %)
</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="106"/>
        <source>the estimate is a valid device configuration (--save FILE writes it)
</source>
        <translation>l&apos;estimation est une configuration d&apos;appareil valide (--save FICHIER l&apos;enregistre)
</translation>
    </message>
    <message>
        <location filename="../app/cli/identify_command.cpp" line="107"/>
        <source>the estimate is not a valid device configuration: %1
</source>
        <translation>l&apos;estimation n&apos;est pas une configuration d&apos;appareil valide : %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="55"/>
        <source>Password for %1: </source>
        <translation>Mot de passe de %1 : </translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="81"/>
        <source>Log in as this account (required once the database has accounts).</source>
        <translation>Se connecter avec ce compte (obligatoire dès que la base de données a des comptes).</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="82"/>
        <source>Read the password from standard input (first line).</source>
        <translation>Lit le mot de passe sur l&apos;entrée standard (première ligne).</translation>
    </message>
    <message>
        <location filename="../app/cli/login_option.cpp" line="122"/>
        <source>Repeat it: </source>
        <translation>Répétez-le : </translation>
    </message>
    <message>
        <location filename="../app/cli/model_command.cpp" line="16"/>
        <source>Evaluate the ULEL dynamic model tau = M(q) ddq + C(q,dq) dq + G(q) + D(dq) at one state.
Prints JSON with tau, M, C, G (SI units) and the reflected motor inertia Ia, which is
reported separately and not included in M or tau. Angles in rad.</source>
        <translation>Évalue le modèle dynamique de l&apos;ULEL tau = M(q) ddq + C(q,dq) dq + G(q) + D(dq) en un état.
Affiche du JSON avec tau, M, C, G (unités SI) et l&apos;inertie moteur ramenée Ia, qui est
donnée à part et n&apos;est incluse ni dans M ni dans tau. Angles en rad.</translation>
    </message>
    <message>
        <location filename="../app/cli/model_command.cpp" line="20"/>
        <source>Joint positions, rad: shoulder,elbow,wrist.</source>
        <translation>Positions articulaires, rad : épaule,coude,poignet.</translation>
    </message>
    <message>
        <location filename="../app/cli/model_command.cpp" line="21"/>
        <source>Joint velocities, rad/s.</source>
        <translation>Vitesses articulaires, rad/s.</translation>
    </message>
    <message>
        <location filename="../app/cli/model_command.cpp" line="22"/>
        <source>Joint accelerations, rad/s^2.</source>
        <translation>Accélérations articulaires, rad/s^2.</translation>
    </message>
    <message>
        <location filename="../app/cli/model_command.cpp" line="23"/>
        <source>Device configuration file (JSON); default: built-in chi_nom and geometry.</source>
        <translation>Fichier de configuration de l&apos;appareil (JSON) ; par défaut : chi_nom et géométrie intégrés.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="37"/>
        <source>Archive a patient: hidden from &apos;ulel patient list&apos; (see --archived), no new session can be
started, and every recorded session stays in the reports. Nothing is deleted.</source>
        <translation>Archive un patient : masqué dans « ulel patient list » (voir --archived), aucune nouvelle séance ne peut être
démarrée, et chaque séance enregistrée reste dans les rapports. Rien n&apos;est supprimé.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="39"/>
        <source>Restore an archived patient: listed again, and sessions can be run.</source>
        <translation>Restaure un patient archivé : de nouveau listé, et des séances peuvent être exécutées.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="40"/>
        <location filename="../app/cli/patient_command.cpp" line="140"/>
        <location filename="../app/cli/report_command.cpp" line="178"/>
        <location filename="../app/cli/session_command.cpp" line="32"/>
        <source>Patient identifier.</source>
        <translation>Identifiant du patient.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="42"/>
        <location filename="../app/cli/patient_changes_command.cpp" line="69"/>
        <source>--patient is required</source>
        <translation>--patient est obligatoire</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="53"/>
        <source>archived patient %1 (restore with &apos;ulel patient restore --patient %1&apos;)
</source>
        <translation>patient %1 archivé (restauration avec « ulel patient restore --patient %1 »)
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="54"/>
        <source>restored patient %1
</source>
        <translation>patient %1 restauré
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="63"/>
        <source>Edit a patient: the options given replace the stored values, the others stay. The new
values are checked as &apos;ulel patient add&apos; checks them; on any error nothing changes.
Ranges are prescribed per joint in degrees.</source>
        <translation>Modifie un patient : les options données remplacent les valeurs enregistrées, les autres restent. Les nouvelles
valeurs sont vérifiées comme « ulel patient add » les vérifie ; en cas d&apos;erreur, rien ne change.
Les amplitudes sont prescrites par articulation, en degrés.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="66"/>
        <source>Identifier of the patient to edit.</source>
        <translation>Identifiant du patient à modifier.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="71"/>
        <source>nothing to change: give at least one field option (see &apos;ulel patient edit --help&apos;)</source>
        <translation>rien à modifier : donnez au moins une option de champ (voir « ulel patient edit --help »)</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="92"/>
        <source>patient %1: nothing changed
</source>
        <translation>patient %1 : rien n&apos;a changé
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_changes_command.cpp" line="93"/>
        <source>edited patient %1: %2
</source>
        <translation>patient %1 modifié : %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="29"/>
        <source>  born          %1
</source>
        <translation>  naissance     %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="30"/>
        <source>  sex           %1
</source>
        <translation>  sexe          %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="31"/>
        <source>  height        %1 m
</source>
        <translation>  taille        %1 m
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="32"/>
        <source>  mass          %1 kg
</source>
        <translation>  masse         %1 kg
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="33"/>
        <source>  affected side %1
</source>
        <translation>  côté atteint  %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="37"/>
        <source>  %1 range %2° to %3°
</source>
        <translation>  amplitude %1 de %2° à %3°
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="42"/>
        <source>  spasm sensitivity %1 (thresholds shoulder/elbow/wrist %2/%3/%4 N·m)
</source>
        <translation>  sensibilité aux spasmes %1 (seuils épaule/coude/poignet %2/%3/%4 N·m)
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
        <translation>  archivé       depuis le %1 (aucune nouvelle séance ; ses séances restent dans les rapports)
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="54"/>
        <source>Add a patient. Ranges are prescribed per joint in degrees.</source>
        <translation>Ajoute un patient. Les amplitudes sont prescrites par articulation, en degrés.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="60"/>
        <location filename="../app/cli/patient_command.cpp" line="144"/>
        <location filename="../app/cli/protocol_command.cpp" line="180"/>
        <location filename="../app/cli/protocol_command.cpp" line="192"/>
        <source>--id is required</source>
        <translation>--id est obligatoire</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="61"/>
        <source>--name is required</source>
        <translation>--name est obligatoire</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="73"/>
        <source>added patient %1
</source>
        <translation>patient %1 ajouté
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="96"/>
        <source>%1  %2  last session %3, %4 completed, RTE%5%6
</source>
        <translation>%1  %2  dernière séance : %3, %4 séance(s) terminée(s), RTE%5%6
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="99"/>
        <source>never</source>
        <comment>no session yet</comment>
        <translation>jamais</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="101"/>
        <source>  (archived)</source>
        <translation>  (archivé)</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="106"/>
        <source>List the patients (archived ones only with --archived or --all): identifier, name, the date of the last
session, the sessions completed, and per joint the trend of the RTE over the last two completed
sessions: ↓ lower (the arm followed the prescribed motion more closely), ↑ higher, → within 5 %,
– not known.</source>
        <translation>Liste les patients (les patients archivés seulement avec --archived ou --all) : identifiant, nom, date de la dernière
séance, séances terminées et, par articulation, la tendance de la RTE sur les deux dernières séances
terminées : ↓ plus basse (le bras a suivi le mouvement prescrit de plus près), ↑ plus haute, → à 5 % près,
– inconnue.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="114"/>
        <source>Print JSON: a list of patient records (&quot;id&quot;, ...) with &quot;archived&quot;, &quot;last_session_at&quot;, &quot;sessions_completed&quot; and &quot;rte_trend&quot; (per joint: &quot;last_percent&quot;, &quot;previous_percent&quot;, &quot;trend&quot;: down, steady, up or unknown).</source>
        <translation>Affiche du JSON : une liste de fiches patient (&quot;id&quot;, ...) avec &quot;archived&quot;, &quot;last_session_at&quot;, &quot;sessions_completed&quot; et &quot;rte_trend&quot; (par articulation : &quot;last_percent&quot;, &quot;previous_percent&quot;, &quot;trend&quot; : down, steady, up ou unknown).</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="117"/>
        <source>List the archived patients only.</source>
        <translation>Liste uniquement les patients archivés.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="118"/>
        <source>List active and archived patients.</source>
        <translation>Liste les patients actifs et archivés.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="122"/>
        <source>--archived and --all exclude each other</source>
        <translation>--archived et --all s&apos;excluent mutuellement</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="130"/>
        <source>no archived patients
</source>
        <translation>aucun patient archivé
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="130"/>
        <source>no patients
</source>
        <translation>aucun patient
</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="137"/>
        <source>Show one patient.</source>
        <translation>Affiche un patient.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_command.cpp" line="162"/>
        <source>usage: ulel patient add|edit|archive|restore|list|show [options] (see &apos;ulel patient add --help&apos;)</source>
        <translation>utilisation : ulel patient add|edit|archive|restore|list|show [options] (voir « ulel patient add --help »)</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="21"/>
        <source>--%1 expects one of %2, got &apos;%3&apos;</source>
        <translation>--%1 attend l&apos;une des valeurs %2, reçu « %3 »</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="39"/>
        <source>unique without regard to case, e.g. hospital number; 1 to 64 characters, trimmed, no control or invisible characters</source>
        <translation>unique sans tenir compte de la casse, par exemple le numéro hospitalier ; 1 à 64 caractères, espaces de début et de fin retirés, sans caractère de contrôle ni invisible</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="43"/>
        <source>Patient identifier (%1).</source>
        <translation>Identifiant du patient (%1).</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="43"/>
        <source>New patient identifier (%1).</source>
        <translation>Nouvel identifiant du patient (%1).</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="45"/>
        <source>Full name.</source>
        <translation>Nom complet.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="46"/>
        <source>Height, m: (0, 3]. The simulator models 1.0 to 2.5 m.</source>
        <translation>Taille, m : (0, 3]. Le simulateur modélise de 1,0 à 2,5 m.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="47"/>
        <source>Body mass, kg: (0, 500]. The simulator models 20 to 250 kg.</source>
        <translation>Masse corporelle, kg : (0, 500]. Le simulateur modélise de 20 à 250 kg.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="48"/>
        <source>Birth date, YYYY-MM-DD, from 1900-01-01 to today.</source>
        <translation>Date de naissance, AAAA-MM-JJ, du 1900-01-01 à aujourd&apos;hui.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="53"/>
        <source> Default: %1.</source>
        <translation> Par défaut : %1.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="57"/>
        <source>female, male, other or unspecified.</source>
        <translation>female, male, other ou unspecified (femme, homme, autre ou non précisé).</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="59"/>
        <source>Affected side: left, right, both or none.</source>
        <translation>Côté atteint : left, right, both ou none (gauche, droit, les deux ou aucun).</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="62"/>
        <source>Prescribed %1 range, degrees: MIN,MAX.</source>
        <translation>Amplitude prescrite de l&apos;articulation %1, en degrés : MIN,MAX.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="63"/>
        <source>Free-text notes.</source>
        <translation>Notes libres.</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="66"/>
        <source>How readily a session reacts to a spasm: low, medium or high (thresholds in SAFETY.md).</source>
        <translation>Réactivité d&apos;une séance à un spasme : low, medium ou high (faible, moyenne ou élevée ; seuils dans SAFETY.md).</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="95"/>
        <source>--%1 expects MIN,MAX in degrees</source>
        <translation>--%1 attend MIN,MAX en degrés</translation>
    </message>
    <message>
        <location filename="../app/cli/patient_options.cpp" line="103"/>
        <source>--spasm-sensitivity must be low, medium or high, not &apos;%1&apos;</source>
        <translation>--spasm-sensitivity doit valoir low, medium ou high, et non « %1 »</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="48"/>
        <source>  %1, %2 repetition(s) x %3 set(s), rest %4 s, controller %5, observer %6
</source>
        <translation>  %1, %2 répétition(s) x %3 série(s), repos %4 s, contrôleur %5, observateur %6
</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="49"/>
        <source>sequential</source>
        <translation>séquentiel</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="49"/>
        <source>simultaneous</source>
        <translation>simultané</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="55"/>
        <source>  %1 %2° to %3°, %4
</source>
        <translation>  %1 %2° à %3°, %4
</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="59"/>
        <source>period %1 s</source>
        <translation>période %1 s</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="60"/>
        <source>peak speed %1°/s</source>
        <translation>vitesse maximale %1°/s</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="76"/>
        <source>Prescribe a passive flexion/extension protocol. Angles in degrees.</source>
        <translation>Prescrit un protocole de flexion/extension passive. Angles en degrés.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="77"/>
        <source>Protocol identifier (unique).</source>
        <translation>Identifiant du protocole (unique).</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="78"/>
        <source>Title.</source>
        <translation>Titre.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="80"/>
        <source>A moving joint, repeatable: NAME:MIN_DEG:MAX_DEG:PERIOD_S (NAME shoulder, elbow or wrist).</source>
        <translation>Une articulation mobilisée, répétable : NOM:MIN_DEG:MAX_DEG:PERIODE_S (NOM shoulder, elbow ou wrist).</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="82"/>
        <source>sequential (one joint at a time, in the --joint order) or simultaneous.</source>
        <translation>sequential (une articulation à la fois, dans l&apos;ordre des --joint) ou simultaneous.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="84"/>
        <source>Cycles per joint per set.</source>
        <translation>Cycles par articulation et par série.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="85"/>
        <source>Sets.</source>
        <translation>Séries.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="86"/>
        <source>Rest between sets, s.</source>
        <translation>Repos entre les séries, s.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="87"/>
        <source>Start at this fraction of the range and widen over 3 cycles.</source>
        <translation>Commence à cette fraction de l&apos;amplitude et l&apos;élargit sur 3 cycles.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="89"/>
        <source>Controller: %1.</source>
        <translation>Contrôleur : %1.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="93"/>
        <source>Observer: %1 (none: the device&apos;s default).</source>
        <translation>Observateur : %1 (none : celui de l&apos;appareil par défaut).</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="96"/>
        <source>Pose to rest in before and after, degrees: shoulder,elbow,wrist.</source>
        <translation>Position de repos avant et après, en degrés : épaule,coude,poignet.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="97"/>
        <source>Free text.</source>
        <translation>Texte libre.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="100"/>
        <source>--id and --name are required</source>
        <translation>--id et --name sont obligatoires</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="102"/>
        <source>at least one --joint NAME:MIN_DEG:MAX_DEG:PERIOD_S is required</source>
        <translation>au moins un --joint NOM:MIN_DEG:MAX_DEG:PERIODE_S est obligatoire</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="111"/>
        <source>--order expects sequential or simultaneous</source>
        <translation>--order attend sequential ou simultaneous</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="115"/>
        <source>--joint expects NAME:MIN_DEG:MAX_DEG:PERIOD_S, got &apos;%1&apos;</source>
        <translation>--joint attend NOM:MIN_DEG:MAX_DEG:PERIODE_S, reçu « %1 »</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="119"/>
        <source>--joint: unknown joint &apos;%1&apos; (shoulder, elbow or wrist)</source>
        <translation>--joint : articulation inconnue « %1 » (shoulder, elbow ou wrist)</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="125"/>
        <source>--joint: %1 given twice</source>
        <translation>--joint : %1 donné deux fois</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="137"/>
        <source>added protocol %1
</source>
        <translation>protocole %1 ajouté
</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="143"/>
        <source>Import a protocol file (JSON, format ulel-protocol version 1; see protocols/README.md).</source>
        <translation>Importe un fichier de protocole (JSON, format ulel-protocol version 1 ; voir protocols/README.md).</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="144"/>
        <source>The protocol file.</source>
        <translation>Le fichier de protocole.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="147"/>
        <source>expected exactly one protocol file</source>
        <translation>un seul fichier de protocole attendu</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="154"/>
        <source>imported protocol %1
</source>
        <translation>protocole %1 importé
</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="159"/>
        <source>List the stored protocols.</source>
        <translation>Liste les protocoles enregistrés.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="160"/>
        <source>Print JSON: a list of objects with &quot;id&quot;, &quot;name&quot;, &quot;created_at&quot;.</source>
        <translation>Affiche du JSON : une liste d&apos;objets avec &quot;id&quot;, &quot;name&quot;, &quot;created_at&quot;.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="164"/>
        <source>no protocols
</source>
        <translation>aucun protocole
</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="178"/>
        <source>Show one protocol.</source>
        <translation>Affiche un protocole.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="179"/>
        <location filename="../app/cli/protocol_command.cpp" line="190"/>
        <location filename="../app/cli/session_command.cpp" line="33"/>
        <source>Protocol identifier.</source>
        <translation>Identifiant du protocole.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="189"/>
        <source>Export a protocol as a JSON file (to --out, or to standard output).</source>
        <translation>Exporte un protocole dans un fichier JSON (vers --out, ou vers la sortie standard).</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="191"/>
        <source>Write to this file instead of standard output.</source>
        <translation>Écrit dans ce fichier au lieu de la sortie standard.</translation>
    </message>
    <message>
        <location filename="../app/cli/protocol_command.cpp" line="214"/>
        <source>usage: ulel protocol add|list|show|export|import [options]</source>
        <translation>utilisation : ulel protocol add|list|show|export|import [options]</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/cli/report_command.cpp" line="106"/>
        <source>Progress report — %1 (%2), %n session(s)
</source>
        <translation>
            <numerusform>Rapport d&apos;évolution — %1 (%2), %n séance
</numerusform>
            <numerusform>Rapport d&apos;évolution — %1 (%2), %n séances
</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="109"/>
        <source>
session %1  %2  %3  %4 s  %5  (%6 samples)  run by %7
</source>
        <translation>
séance %1  %2  %3  %4 s  %5  (%6 échantillons)  menée par %7
</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="119"/>
        <location filename="../app/cli/session_run.cpp" line="48"/>
        <source>joint</source>
        <translation>articulation</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="136"/>
        <source>  %1 k, b withheld: %2
</source>
        <translation>  %1 k, b non retenus : %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="145"/>
        <source>  note by %1: %2
</source>
        <translation>  note de %1 : %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="150"/>
        <source>
Trend across sessions (least-squares slope per session; first → last):
</source>
        <translation>
Évolution au fil des séances (pente des moindres carrés par séance ; première → dernière) :
</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="155"/>
        <source>%1 %2 → %3 (slope %4)</source>
        <translation>%1 %2 → %3 (pente %4)</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="172"/>
        <source>A patient&apos;s progress: per session the date, protocol, duration, status, RTE and MCV, interaction-torque
peak and RMS, passive stiffness and viscosity per joint, its safety events (trips, spasms, alarms) in the
reader&apos;s language; and the trend across sessions.</source>
        <translation>L&apos;évolution d&apos;un patient : par séance la date, le protocole, la durée, le statut, la RTE et la MCV, le couple d&apos;interaction
maximal et efficace, la raideur et la viscosité passives par articulation, ses événements de sécurité (déclenchements, spasmes, alarmes)
dans la langue du lecteur ; et l&apos;évolution au fil des séances.</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="179"/>
        <source>Print JSON: {&quot;patient&quot;: {...}, &quot;sessions&quot;: [...], &quot;trend&quot;: {...}}.</source>
        <translation>Affiche du JSON : {&quot;patient&quot;: {...}, &quot;sessions&quot;: [...], &quot;trend&quot;: {...}}.</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="180"/>
        <source>Write the PDF report (the GUI&apos;s export) to FILE instead of printing.</source>
        <translation>Écrire le rapport PDF (l&apos;export de l&apos;interface) dans FILE au lieu de l&apos;afficher.</translation>
    </message>
    <message>
        <location filename="../app/cli/report_command.cpp" line="184"/>
        <location filename="../app/cli/therapist_command.cpp" line="22"/>
        <source>--%1 is required</source>
        <translation>--%1 est obligatoire</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="26"/>
        <source>Run one therapy session for a patient with a stored protocol on the simulated robot (or the real one:
--backend canopen), and record it.
Lockstep by default (as fast as the CPU allows, deterministic); --realtime paces it at 1 kHz wall clock.</source>
        <translation>Exécute une séance de rééducation pour un patient avec un protocole enregistré sur le robot simulé (ou le robot réel :
--backend canopen), et l&apos;enregistre.
Pas à pas par défaut (aussi vite que le processeur le permet, déterministe) ; --realtime la cadence à 1 kHz en temps réel.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="37"/>
        <source>Robot backend: %1 (simulated robot) or %2 (the real robot over CAN).</source>
        <translation>Robot : %1 (robot simulé) ou %2 (le robot réel sur le bus CAN).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="41"/>
        <source>Simulated arm: none, A, B or H,M (default: the patient&apos;s height and mass).</source>
        <translation>Bras simulé : none, A, B ou H,M (par défaut : la taille et la masse du patient).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="42"/>
        <source>Spastic stretch-reflex gain of the simulated arm, N·m·s/rad (above 0.3 rad/s).</source>
        <translation>Gain du réflexe d&apos;étirement spastique du bras simulé, N·m·s/rad (au-dessus de 0,3 rad/s).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="45"/>
        <source>Where the simulated arm starts, degrees (default: the protocol&apos;s rest pose).</source>
        <translation>Position de départ du bras simulé, en degrés (par défaut : la position de repos du protocole).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="46"/>
        <source>Wall-clock 1 kHz (SCHED_FIFO and mlockall where permitted).</source>
        <translation>Temps réel à 1 kHz (SCHED_FIFO et mlockall si autorisés).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="47"/>
        <source>Store every 1 kHz sample (default: every 10th, 100 Hz).</source>
        <translation>Enregistre chaque échantillon à 1 kHz (par défaut : un sur 10, 100 Hz).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="50"/>
        <source>Store samples as float64, bit-exact (default float32: ~1e-7 relative, finer than the encoders).</source>
        <translation>Enregistre les échantillons en float64, à l&apos;identique (par défaut float32 : ~1e-7 en relatif, plus fin que les codeurs).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="51"/>
        <source>Seed of the simulated plant.</source>
        <translation>Graine du procédé simulé.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="54"/>
        <source>Simulate a spasm (repeatable, up to 8): AT_S:JOINT:TORQUE_NM[:DURATION_S], JOINT shoulder, elbow or wrist, duration 1 s by default; the torque opposes the joint&apos;s motion at onset.</source>
        <translation>Simule un spasme (répétable, jusqu&apos;à 8) : AT_S:JOINT:TORQUE_NM[:DURATION_S], JOINT shoulder, elbow ou wrist, durée 1 s par défaut ; le couple s&apos;oppose au mouvement de l&apos;articulation à son début.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="58"/>
        <source>Print the session&apos;s results as JSON.</source>
        <translation>Affiche les résultats de la séance en JSON.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="62"/>
        <source>--patient and --protocol are required</source>
        <translation>--patient et --protocol sont obligatoires</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="65"/>
        <source>unknown backend &apos;%1&apos; (valid: %2)</source>
        <translation>robot inconnu « %1 » (valides : %2)</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="89"/>
        <source>--spasm: %1</source>
        <translation>--spasm : %1</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="112"/>
        <source>Write the therapist&apos;s note on an ended session; the progress report prints it with the session.
Writing again replaces the note shown; every version is kept (and audited).</source>
        <translation>Rédige la note du thérapeute sur une séance terminée ; le rapport de progression l’imprime avec la séance.
Une nouvelle note remplace celle affichée ; chaque version est conservée (et journalisée).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="116"/>
        <source>Session id (as &apos;ulel report&apos; lists it).</source>
        <translation>Identifiant de la séance (tel que « ulel report » le liste).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="117"/>
        <source>The note (up to 4000 characters; \n for a line break).</source>
        <translation>La note (4000 caractères au plus ; \n pour un saut de ligne).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="121"/>
        <source>--session and --text are required</source>
        <translation>--session et --text sont obligatoires</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="137"/>
        <source>session %1: note %2 written
</source>
        <translation>séance %1 : note %2 enregistrée
</translation>
    </message>
    <message>
        <location filename="../app/cli/session_command.cpp" line="145"/>
        <source>usage: ulel session run|note [options] (see &apos;ulel session run --help&apos;)</source>
        <translation>utilisation : ulel session run|note [options] (voir « ulel session run --help »)</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="41"/>
        <source>session %1: %2 after %3 s (%4 samples produced, %5 stored)
</source>
        <translation>séance %1 : %2 après %3 s (%4 échantillons produits, %5 enregistrés)
</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="67"/>
        <source>%1 passive resistance withheld: %2
</source>
        <translation>%1 résistance passive non retenue : %2
</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="70"/>
        <source>timing: %1 cycles, %2 overruns, wake-up latency p50/p99/p99.9/max %3/%4/%5/%6 µs, compute p50/max %7/%8 µs%9
</source>
        <translation>temporisation : %1 cycles, %2 dépassements, latence de réveil p50/p99/p99.9/max %3/%4/%5/%6 µs, calcul p50/max %7/%8 µs%9
</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="81"/>
        <source>, %1 telemetry samples dropped</source>
        <translation>, %1 échantillons de télémétrie perdus</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="82"/>
        <source>events: %1 dropped (the event ring was full)
</source>
        <translation>événements : %1 perdus (la file des événements était pleine)
</translation>
    </message>
    <message>
        <location filename="../app/cli/session_run.cpp" line="103"/>
        <source>note: the protocol names no observer; the device default &apos;%1&apos; estimates τh
</source>
        <translation>remarque : le protocole ne nomme aucun observateur ; l&apos;observateur par défaut de l&apos;appareil, « %1 », estime τh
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
estimation du couple d&apos;interaction face au vrai tau_h du procédé (N·m) : erreur efficace / erreur maximale
</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="55"/>
        <source>Run the simulated exoskeleton-plus-arm plant closed-loop in lockstep (1 ms control period,
deterministic) and print per-joint tracking figures: RTE and MCV as thesis Table 4.1 defines
them, over the metrics window.</source>
        <translation>Exécute le procédé simulé exosquelette et bras en boucle fermée pas à pas (période de commande 1 ms,
déterministe) et affiche les indicateurs de suivi par articulation : RTE et MCV tels que le tableau 4.1 de la thèse
les définit, sur la fenêtre de mesure.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="59"/>
        <source>Simulated duration, s.</source>
        <translation>Durée simulée, s.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="61"/>
        <source>Reference: thesis-4.29 (eq. 4.29, from q(0) = [0, 90°, 0]).</source>
        <translation>Référence : thesis-4.29 (éq. 4.29, depuis q(0) = [0, 90°, 0]).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="66"/>
        <source>Controller:%1</source>
        <translation>Contrôleur :%1</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="69"/>
        <source>Simulated arm: none, A (1.71 m, 74 kg), B (1.69 m, 70 kg) or H,M (m, kg).</source>
        <translation>Bras simulé : none, A (1,71 m, 74 kg), B (1,69 m, 70 kg) ou H,M (m, kg).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="70"/>
        <source>Random seed of the plant (noise, parameter perturbation).</source>
        <translation>Graine aléatoire du procédé (bruit, perturbation des paramètres).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="72"/>
        <source>Additive white noise on the measured positions at this SNR, dB (default: none).</source>
        <translation>Bruit blanc additif sur les positions mesurées à ce RSB, dB (par défaut : aucun).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="74"/>
        <source>Relative 1-sigma perturbation of the plant&apos;s true parameters.</source>
        <translation>Perturbation relative (1 sigma) des vrais paramètres du procédé.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="75"/>
        <source>Start of the metrics window, s.</source>
        <translation>Début de la fenêtre de mesure, s.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="76"/>
        <source>End of the metrics window, s (default: the end).</source>
        <translation>Fin de la fenêtre de mesure, s (par défaut : la fin).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="81"/>
        <source>Interaction-torque observer:%1</source>
        <translation>Observateur du couple d&apos;interaction :%1</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="83"/>
        <source>External torque on the joints: thesis-5.18 (eq. 5.18, from t = 5 s) or none.</source>
        <translation>Couple externe sur les articulations : thesis-5.18 (éq. 5.18, à partir de t = 5 s) ou none.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="85"/>
        <source>Feed the observer&apos;s velocity estimate to the controller.</source>
        <translation>Fournit au contrôleur la vitesse estimée par l&apos;observateur.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="87"/>
        <source>No command delay and no current-loop lag: the plant applies exactly the command (an
idealisation, to show what the real actuator costs the observers).</source>
        <translation>Ni retard de commande ni retard de la boucle de courant : le procédé applique exactement la commande (une
idéalisation, pour montrer ce que l&apos;actionneur réel coûte aux observateurs).</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="90"/>
        <source>Print JSON instead of a table.</source>
        <translation>Affiche du JSON au lieu d&apos;un tableau.</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="103"/>
        <source>--duration must be in (0, 86400] s</source>
        <translation>--duration doit être dans (0, 86400] s</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="105"/>
        <source>unknown trajectory &apos;%1&apos; (valid: thesis-4.29)</source>
        <translation>trajectoire inconnue « %1 » (valide : thesis-4.29)</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="118"/>
        <source>--perturbation must be in [0, 0.5]</source>
        <translation>--perturbation doit être dans [0, 0.5]</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="127"/>
        <source>unknown external torque &apos;%1&apos; (valid: thesis-5.18, none)</source>
        <translation>couple externe inconnu « %1 » (valides : thesis-5.18, none)</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="135"/>
        <source>the metrics window must satisfy 0 &lt;= --metrics-from &lt; --metrics-to and start before the end</source>
        <translation>la fenêtre de mesure doit vérifier 0 &lt;= --metrics-from &lt; --metrics-to et commencer avant la fin</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="155"/>
        <source>--observer-velocity needs an --observer</source>
        <translation>--observer-velocity nécessite un --observer</translation>
    </message>
    <message>
        <location filename="../app/cli/simulate_command.cpp" line="184"/>
        <source>Simulated %1 s of %2 with controller %3, subject %4; metrics over %5–%6 s.</source>
        <translation>%1 s simulées de %2 avec le contrôleur %3, sujet %4 ; indicateurs sur %5–%6 s.</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="49"/>
        <source>system (no login)</source>
        <translation>système (sans connexion)</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="50"/>
        <source>disabled</source>
        <comment>account status</comment>
        <translation>désactivé</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="51"/>
        <source>locked until %1</source>
        <translation>verrouillé jusqu&apos;au %1</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="52"/>
        <source>active</source>
        <comment>account status</comment>
        <translation>actif</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="58"/>
        <source>Create an account. The first account of a database must be an admin and needs no login;
afterwards only an admin (--user) creates accounts. The new password (at least 10 characters,
not the username) is asked twice on the terminal, or read from the next line of standard input
with --password-stdin (after the admin&apos;s own password), or from ULEL_NEW_PASSWORD.</source>
        <translation>Crée un compte. Le premier compte d&apos;une base de données doit être un administrateur et ne demande pas de connexion ;
ensuite seul un administrateur (--user) crée des comptes. Le nouveau mot de passe (au moins 10 caractères,
différent du nom d&apos;utilisateur) est demandé deux fois dans le terminal, ou lu sur la ligne suivante de l&apos;entrée standard
avec --password-stdin (après le mot de passe de l&apos;administrateur), ou dans ULEL_NEW_PASSWORD.</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="62"/>
        <source>Login name: 1..64 of a-z 0-9 . _ -</source>
        <translation>Nom de connexion : 1 à 64 caractères parmi a-z 0-9 . _ -</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="63"/>
        <source>Display name (default: the username).</source>
        <translation>Nom affiché (par défaut : le nom d&apos;utilisateur).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="64"/>
        <source>therapist or admin.</source>
        <translation>therapist ou admin.</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="69"/>
        <source>--role expects therapist or admin, got &apos;%1&apos;</source>
        <translation>--role attend therapist ou admin, reçu « %1 »</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="75"/>
        <location filename="../app/cli/therapist_command.cpp" line="139"/>
        <source>New password for %1: </source>
        <translation>Nouveau mot de passe de %1 : </translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="77"/>
        <source>added admin %1
</source>
        <translation>administrateur %1 ajouté
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="77"/>
        <source>added therapist %1
</source>
        <translation>kinésithérapeute %1 ajouté
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="84"/>
        <source>List the accounts (admins only).</source>
        <translation>Liste les comptes (administrateurs uniquement).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="85"/>
        <source>Print JSON: a list of objects with &quot;username&quot;, &quot;role&quot;, &quot;status&quot;, ...</source>
        <translation>Affiche du JSON : une liste d&apos;objets avec &quot;username&quot;, &quot;role&quot;, &quot;status&quot;, ...</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="90"/>
        <source>no accounts
</source>
        <translation>aucun compte
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="114"/>
        <source>Re-enable an account and clear its lock (admins only).</source>
        <translation>Réactive un compte et lève son verrouillage (administrateurs uniquement).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="115"/>
        <source>Disable an account (admins only).</source>
        <translation>Désactive un compte (administrateurs uniquement).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="116"/>
        <source>The account.</source>
        <translation>Le compte.</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="122"/>
        <source>enabled %1
</source>
        <translation>%1 réactivé
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="122"/>
        <source>disabled %1
</source>
        <translation>%1 désactivé
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="129"/>
        <source>Change your own password, or (admins) set another account&apos;s with --username. The new password
is read like for &apos;therapist add&apos;.</source>
        <translation>Change votre propre mot de passe, ou (administrateurs) celui d&apos;un autre compte avec --username. Le nouveau mot de passe
est lu comme pour « therapist add ».</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="131"/>
        <source>The account (default: --user).</source>
        <translation>Le compte (par défaut : --user).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="135"/>
        <source>this database has no accounts yet</source>
        <translation>cette base de données n&apos;a pas encore de compte</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="141"/>
        <source>password of %1 changed
</source>
        <translation>mot de passe de %1 modifié
</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="148"/>
        <source>Show or (admins) set the lockout rule: lock an account after N wrong passwords for M minutes.</source>
        <translation>Affiche ou (administrateurs) règle le verrouillage : verrouiller un compte après N mots de passe erronés pendant M minutes.</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="149"/>
        <source>Wrong passwords in a row that lock the account (1..100).</source>
        <translation>Mots de passe erronés consécutifs qui verrouillent le compte (1 à 100).</translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="150"/>
        <source>How long the lock lasts (1..1440).</source>
        <translation>Durée du verrouillage (1 à 1440).</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/cli/therapist_command.cpp" line="163"/>
        <source>lock after %n wrong passwords for %1 min
</source>
        <translation>
            <numerusform>verrouillage après %n mot de passe erroné pendant %1 min
</numerusform>
            <numerusform>verrouillage après %n mots de passe erronés pendant %1 min
</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/cli/therapist_command.cpp" line="172"/>
        <source>usage: ulel therapist add|list|disable|enable|passwd|policy [options]</source>
        <translation>utilisation : ulel therapist add|list|disable|enable|passwd|policy [options]</translation>
    </message>
    <message>
        <location filename="../app/gui/session/session_precheck.cpp" line="100"/>
        <source>the real robot runs at the wall clock: a lockstep session over CAN needs drives that step per SYNC (`ulel drives simulate --sync-clock`)</source>
        <translation>le robot réel fonctionne en temps réel : une séance en pas à pas sur le bus CAN nécessite des variateurs qui avancent à chaque SYNC (`ulel drives simulate --sync-clock`)</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="20"/>
        <source>no clinic set: reports are headed &quot;ULEL therapy station&quot; (an admin sets it with &apos;ulel clinic set --name NAME&apos;)
</source>
        <translation>aucun établissement défini : les rapports portent l’en-tête « Poste de thérapie ULEL » (un administrateur le définit avec « ulel clinic set --name NOM »)
</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="24"/>
        <source>clinic: %1
</source>
        <translation>établissement : %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="25"/>
        <source>contact: %1
</source>
        <translation>coordonnées : %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="30"/>
        <source>Show the clinic&apos;s name and contact line, as the reports&apos; header shows them.</source>
        <translation>Affiche le nom et les coordonnées de l’établissement, tels que l’en-tête des rapports les montre.</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="40"/>
        <source>Set (admins) the clinic&apos;s name and contact line (address, phone) that head every progress report.
An option left out keeps its stored value; --contact &quot;&quot; removes the contact line.</source>
        <translation>Définit (administrateurs) le nom et les coordonnées (adresse, téléphone) de l’établissement en tête de chaque rapport de progression.
Une option omise garde sa valeur enregistrée ; --contact &quot;&quot; supprime la ligne de coordonnées.</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="42"/>
        <source>The clinic&apos;s name (one line, 1 to 120 characters).</source>
        <translation>Le nom de l’établissement (une ligne, 1 à 120 caractères).</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="43"/>
        <source>Address and phone (one line, up to 200 characters).</source>
        <translation>Adresse et téléphone (une ligne, 200 caractères au plus).</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="46"/>
        <source>--name or --contact is required</source>
        <translation>--name ou --contact est obligatoire</translation>
    </message>
    <message>
        <location filename="../app/cli/clinic_command.cpp" line="66"/>
        <source>usage: ulel clinic show|set [options]</source>
        <translation>utilisation : ulel clinic show|set [options]</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="12"/>
        <source>--backend canopen: the CAN interface (default: the device file&apos;s, else can0).</source>
        <translation>--backend canopen : l&apos;interface CAN (par défaut : celle du fichier de l&apos;appareil, sinon can0).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="13"/>
        <source>--backend canopen: device configuration file (JSON) with its &quot;can&quot; object.</source>
        <translation>--backend canopen : fichier de configuration de l&apos;appareil (JSON) avec son objet &quot;can&quot;.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="16"/>
        <source>--backend canopen: control period, 1, 2, 5 or 10 ms (default: the device file&apos;s, else 1).</source>
        <translation>--backend canopen : période de commande, 1, 2, 5 ou 10 ms (par défaut : celle du fichier de l&apos;appareil, sinon 1).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="20"/>
        <source>--backend canopen: the exoskeleton is at the device&apos;s reference pose (can.joints[].reference_rad); reference the drives there before the session (needed once after the drives power up).</source>
        <translation>--backend canopen : l&apos;exosquelette est à la pose de référence du dispositif (can.joints[].reference_rad) ; y référencer les variateurs avant la séance (nécessaire une fois après la mise sous tension des variateurs).</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="24"/>
        <source>--backend canopen: the drives are `ulel drives simulate --sync-clock`; run in lockstep with them.</source>
        <translation>--backend canopen : les variateurs sont `ulel drives simulate --sync-clock` ; la séance avance pas à pas avec eux.</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="31"/>
        <source>--%1 is an option of the simulated arm, not of --backend canopen</source>
        <translation>--%1 est une option du bras simulé, pas de --backend canopen</translation>
    </message>
    <message>
        <location filename="../app/cli/session_can_options.cpp" line="35"/>
        <source>--config and --device-config: give one device configuration</source>
        <translation>--config et --device-config : donnez une seule configuration de l&apos;appareil</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="22"/>
        <source>ulel hardware reference --interface IF --confirm-pose: reference the drives&apos; incremental encoders.
Place the exoskeleton at the device&apos;s reference pose first (the device file&apos;s
can.joints[].reference_rad); the drives then home on the current position (CiA 402 method 37),
nothing moves, and they stay referenced until they power off or reset. Sessions over CAN refuse
unreferenced drives.</source>
        <translation>ulel hardware reference --interface IF --confirm-pose : référence les codeurs incrémentaux des variateurs.
Placez d&apos;abord l&apos;exosquelette à la pose de référence du dispositif (can.joints[].reference_rad
du fichier du dispositif) ; les variateurs font alors leur prise d&apos;origine sur la position actuelle
(méthode CiA 402 37), rien ne bouge, et ils restent référencés jusqu&apos;à leur mise hors tension ou
réinitialisation. Les séances sur CAN refusent des variateurs non référencés.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="28"/>
        <source>CAN interface (default: the device file&apos;s, else can0).</source>
        <translation>Interface CAN (par défaut : celle du fichier du dispositif, sinon can0).</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="29"/>
        <source>Device configuration file (JSON) with its &quot;can&quot; object.</source>
        <translation>Fichier de configuration du dispositif (JSON) avec son objet &quot;can&quot;.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="30"/>
        <source>Confirm that the exoskeleton is at the device&apos;s reference pose.</source>
        <translation>Confirmer que l&apos;exosquelette est à la pose de référence du dispositif.</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="34"/>
        <source>expected: ulel hardware reference --confirm-pose ...</source>
        <translation>attendu : ulel hardware reference --confirm-pose ...</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="36"/>
        <source>--confirm-pose is required: place the exoskeleton at the device&apos;s reference pose, then confirm it with --confirm-pose</source>
        <translation>--confirm-pose est requis : placez l&apos;exosquelette à la pose de référence du dispositif, puis confirmez-la avec --confirm-pose</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="50"/>
        <source>--interface must name a CAN interface</source>
        <translation>--interface doit nommer une interface CAN</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="56"/>
        <source>node %1 (%2): %3 at %4°
</source>
        <translation>nœud %1 (%2) : %3 à %4°
</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="59"/>
        <source>referenced</source>
        <translation>référencé</translation>
    </message>
    <message>
        <location filename="../app/cli/hardware_reference_command.cpp" line="59"/>
        <source>not referenced</source>
        <translation>non référencé</translation>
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
        <translation>commande adaptative par modes glissants terminaux intégraux (thèse, ch. 4)</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="28"/>
        <source>Adaptive</source>
        <translation>Adaptative</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="29"/>
        <source>adaptive control with the online parameter estimator (ch. 3)</source>
        <translation>commande adaptative avec l’estimateur de paramètres en ligne (ch. 3)</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="30"/>
        <source>Adaptive, no estimator</source>
        <translation>Adaptative, sans estimateur</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="31"/>
        <source>adaptive control without the estimator (ch. 3)</source>
        <translation>commande adaptative sans l’estimateur (ch. 3)</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="32"/>
        <source>PD</source>
        <translation>PD</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="32"/>
        <source>PD with gravity compensation</source>
        <translation>PD avec compensation de la gravité</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="36"/>
        <source>Sliding-mode momentum</source>
        <translation>Quantité de mouvement, modes glissants</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="37"/>
        <source>third-order sliding-mode observer on the generalized momentum</source>
        <translation>observateur par modes glissants du troisième ordre sur la quantité de mouvement généralisée</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="38"/>
        <source>EKF + sliding-mode momentum</source>
        <translation>EKF + modes glissants</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="39"/>
        <source>sliding-mode momentum observer on a positions-only EKF&apos;s velocity</source>
        <translation>observateur par modes glissants sur la vitesse d’un EKF des seules positions</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="40"/>
        <source>SMO (thesis)</source>
        <translation>SMO (thèse)</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="41"/>
        <source>the thesis&apos;s sliding-mode observer (ch. 5)</source>
        <translation>l’observateur par modes glissants de la thèse (ch. 5)</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="42"/>
        <source>EKF</source>
        <translation>EKF</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="42"/>
        <source>extended Kalman filter</source>
        <translation>filtre de Kalman étendu</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="43"/>
        <source>Momentum</source>
        <translation>Quantité de mouvement</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="44"/>
        <source>generalized-momentum observer</source>
        <translation>observateur de la quantité de mouvement généralisée</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="45"/>
        <source>No observer</source>
        <translation>Aucun observateur</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="45"/>
        <source>no observer</source>
        <translation>aucun observateur</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="60"/>
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="62"/>
        <location filename="../app/text/enum_text.cpp" line="88"/>
        <source>completed</source>
        <translation>terminée</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="64"/>
        <location filename="../app/text/enum_text.cpp" line="92"/>
        <source>stopped</source>
        <translation>arrêtée</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="66"/>
        <location filename="../app/text/enum_text.cpp" line="94"/>
        <source>faulted</source>
        <translation>en défaut</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="68"/>
        <source>interrupted</source>
        <translation>interrompue</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="76"/>
        <source>idle</source>
        <translation>au repos</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="78"/>
        <source>pre-checks</source>
        <translation>vérifications préalables</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="80"/>
        <source>ramp-in</source>
        <translation>rampe d’entrée</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="82"/>
        <source>exercise</source>
        <translation>exercice</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="84"/>
        <source>paused</source>
        <translation>en pause</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="86"/>
        <source>ramp-out</source>
        <translation>rampe de sortie</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="90"/>
        <source>stopping</source>
        <translation>arrêt en cours</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="102"/>
        <source>female</source>
        <translation>féminin</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="104"/>
        <source>male</source>
        <translation>masculin</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="106"/>
        <source>other</source>
        <translation>autre</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="108"/>
        <source>not specified</source>
        <translation>non précisé</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="116"/>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="118"/>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="120"/>
        <source>both</source>
        <translation>les deux</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="122"/>
        <source>none</source>
        <translation>aucun</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="130"/>
        <source>low</source>
        <translation>faible</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="132"/>
        <source>medium</source>
        <translation>moyenne</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="134"/>
        <source>high</source>
        <translation>élevée</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="142"/>
        <source>therapist</source>
        <translation>thérapeute</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="144"/>
        <source>administrator</source>
        <translation>administrateur</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="152"/>
        <source>edited</source>
        <translation>modification</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="154"/>
        <source>inserted</source>
        <translation>insertion</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="156"/>
        <source>missing</source>
        <translation>suppression</translation>
    </message>
    <message>
        <location filename="../app/text/enum_text.cpp" line="158"/>
        <source>tail</source>
        <translation>fin du journal</translation>
    </message>
</context>
<context>
    <name>ulel::event</name>
    <message>
        <location filename="../app/text/event_text.cpp" line="30"/>
        <source>idle</source>
        <translation>au repos</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="31"/>
        <source>pre-checks</source>
        <translation>vérifications</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="32"/>
        <source>ramp-in</source>
        <translation>montée en charge</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="33"/>
        <source>exercise</source>
        <translation>exercice</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="34"/>
        <source>paused</source>
        <translation>en pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="35"/>
        <source>ramp-out</source>
        <translation>retour</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="36"/>
        <source>completed</source>
        <translation>terminée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="37"/>
        <source>stopping</source>
        <translation>arrêt en cours</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="38"/>
        <source>stopped</source>
        <translation>arrêtée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="39"/>
        <source>faulted</source>
        <translation>en défaut</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="42"/>
        <source>start</source>
        <translation>démarrer</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="43"/>
        <source>pause</source>
        <translation>pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="44"/>
        <source>resume</source>
        <translation>reprendre</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="45"/>
        <source>stop</source>
        <translation>arrêter</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="46"/>
        <source>emergency stop</source>
        <translation>arrêt d’urgence</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="49"/>
        <source>the session has not started yet</source>
        <translation>la séance n’a pas encore commencé</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="50"/>
        <source>the session has already started</source>
        <translation>la séance a déjà commencé</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="51"/>
        <source>the session is not paused</source>
        <translation>la séance n’est pas en pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="52"/>
        <source>the session is already paused</source>
        <translation>la séance est déjà en pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="53"/>
        <source>the arm is not moving yet</source>
        <translation>le bras ne bouge pas encore</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="54"/>
        <source>the session is already stopping</source>
        <translation>la séance est déjà en cours d’arrêt</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="55"/>
        <source>the session has ended</source>
        <translation>la séance est terminée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="56"/>
        <source>too many commands at once</source>
        <translation>trop de commandes à la fois</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="60"/>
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
        <source>Pre-checks failed: the %1&apos;s position is not referenced (confirm the reference pose first)</source>
        <translation>Échec des vérifications préalables : la position de l&apos;articulation %1 n&apos;est pas référencée (confirmez d&apos;abord la pose de référence)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="115"/>
        <source>Pre-checks failed: the %1 is %2° from the start position (tolerance %3°)</source>
        <translation>Échec des vérifications : %1 à %2° de la position de départ (tolérance %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="121"/>
        <source>Drive fault on the %1 (error code 0x%2): safe stop</source>
        <translation>Défaut du variateur (%1, code d&apos;erreur 0x%2) : arrêt de sécurité</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="125"/>
        <source>Brake of the %1 not released after %2 s: no torque applied, session stopped</source>
        <translation>Frein non desserré (%1) après %2 s : aucun couple appliqué, séance arrêtée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="129"/>
        <source>Brake of the %1 not engaged %2 s after the end: drives disabled anyway</source>
        <translation>Frein non serré (%1) %2 s après la fin : variateurs désactivés quand même</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="133"/>
        <source>Maximum session length reached (%1 s): controlled stop</source>
        <translation>Durée maximale de séance atteinte (%1 s) : arrêt contrôlé</translation>
    </message>
</context>
<context>
    <name>ulel::session</name>
    <message>
        <location filename="../app/session/can_backend_choice.cpp" line="22"/>
        <source>the CAN interface must be named</source>
        <translation>l&apos;interface CAN doit être nommée</translation>
    </message>
    <message>
        <location filename="../app/session/can_backend_choice.cpp" line="28"/>
        <source>the control period must be 1, 2, 5 or 10 ms</source>
        <translation>la période de commande doit valoir 1, 2, 5 ou 10 ms</translation>
    </message>
    <message>
        <location filename="../app/session/robot_referencing.cpp" line="24"/>
        <source>the CAN configuration: %1</source>
        <translation>la configuration CAN : %1</translation>
    </message>
    <message>
        <location filename="../app/session/robot_referencing.cpp" line="27"/>
        <source>the CAN bus %1: %2</source>
        <translation>le bus CAN %1 : %2</translation>
    </message>
    <message>
        <location filename="../app/session/robot_referencing.cpp" line="31"/>
        <source>the drives did not start up: %1</source>
        <translation>les variateurs n&apos;ont pas démarré : %1</translation>
    </message>
    <message>
        <location filename="../app/session/robot_referencing.cpp" line="38"/>
        <source>the drives could not be referenced: %1</source>
        <translation>les variateurs n&apos;ont pas pu être référencés : %1</translation>
    </message>
    <message>
        <location filename="../app/session/robot_referencing.cpp" line="47"/>
        <source>the %1 drive (node %2) is not referenced (incremental encoder): place the exoskeleton at the device&apos;s reference pose and confirm it</source>
        <translation>le variateur de l&apos;articulation %1 (nœud %2) n&apos;est pas référencé (codeur incrémental) : placez l&apos;exosquelette à la pose de référence du dispositif et confirmez-la</translation>
    </message>
    <message>
        <location filename="../app/session/session_recording.cpp" line="16"/>
        <source>a recorded session needs a database file (the recorder opens a connection of its own)</source>
        <translation>une séance enregistrée nécessite un fichier de base de données (l&apos;enregistreur ouvre sa propre connexion)</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="59"/>
        <source>a session cannot be recorded as starting in the future</source>
        <translation>une séance ne peut pas être enregistrée comme commençant dans le futur</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="131"/>
        <source>the session cannot be planned: %1</source>
        <translation>la séance ne peut pas être planifiée : %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="143"/>
        <source>the real robot runs at the wall clock: a lockstep session over CAN needs drives that step per SYNC (simulated drives on the SYNC clock)</source>
        <translation>le robot réel fonctionne en temps réel : une séance en pas à pas sur le bus CAN nécessite des variateurs qui avancent à chaque SYNC (des variateurs simulés sur l&apos;horloge SYNC)</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="169"/>
        <source>the drives did not switch on: %1</source>
        <translation>les variateurs ne se sont pas mis sous tension : %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="178"/>
        <source>the robot gave no healthy sample after switching on: %1</source>
        <translation>le robot n&apos;a donné aucune mesure saine après la mise sous tension : %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_service.cpp" line="184"/>
        <source>the CAN transport failed: %1</source>
        <translation>le transport CAN a échoué : %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="77"/>
        <source>the arm&apos;s start pose: %1 %2° is outside %3° to %4°, the range the session may use (the limit switches %5° to %6° less the safety margin, and the patient&apos;s prescribed range)</source>
        <translation>position de départ du bras : %1 %2° est hors de %3° à %4°, l&apos;amplitude que la séance peut utiliser (les fins de course %5° à %6° moins la marge de sécurité, et l&apos;amplitude prescrite au patient)</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="81"/>
        <source>the arm&apos;s start pose: %1 %2° is outside %3° to %4°, the range the session may use (the limit switches %5° to %6° less the safety margin)</source>
        <translation>position de départ du bras : %1 %2° est hors de %3° à %4°, l&apos;amplitude que la séance peut utiliser (les fins de course %5° à %6° moins la marge de sécurité)</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="91"/>
        <source>the session cannot be built: %1</source>
        <translation>la séance ne peut pas être construite : %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="97"/>
        <source>safety configuration: %1</source>
        <translation>configuration de sécurité : %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="104"/>
        <source>patient %1 is archived (since %2): no session can be started until the patient is restored</source>
        <translation>le patient %1 est archivé (depuis le %2) : aucune séance ne peut être démarrée tant que le patient n&apos;est pas restauré</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="119"/>
        <source>protocol &quot;%1&quot; is not acceptable for patient %2:%3</source>
        <translation>le protocole « %1 » n&apos;est pas acceptable pour le patient %2 :%3</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="133"/>
        <source>patient %1 (%2 m, %3 kg) is outside what the simulated arm models (height 1.0 to 2.5 m, mass 20 to 250 kg); choose another simulated arm</source>
        <translation>le patient %1 (%2 m, %3 kg) est hors de ce que le bras simulé modélise (taille de 1,0 à 2,5 m, masse de 20 à 250 kg) ; choisissez un autre bras simulé</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="152"/>
        <source>the device&apos;s default_observer must name an observer, not &quot;none&quot;</source>
        <translation>le default_observer de l&apos;appareil doit nommer un observateur, et non &quot;none&quot;</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="192"/>
        <source>protocol &quot;%1&quot; would last %2 s (%3 min) from this start pose, longer than the device&apos;s maximum session length of %4 s (%5 min)</source>
        <translation>le protocole « %1 » durerait %2 s (%3 min) depuis cette position de départ, plus que la durée maximale de séance de l&apos;appareil, %4 s (%5 min)</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="221"/>
        <source>the simulated arm: %1</source>
        <translation>le bras simulé : %1</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="230"/>
        <source>the spasticity gain must be positive (N·m·s/rad)</source>
        <translation>le gain de spasticité doit être positif (N·m·s/rad)</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="234"/>
        <source>the spasticity gain needs a simulated arm (one chosen, or the patient&apos;s height and mass)</source>
        <translation>le gain de spasticité nécessite un bras simulé (un bras choisi, ou la taille et la masse du patient)</translation>
    </message>
    <message>
        <location filename="../app/session/session_setup.cpp" line="251"/>
        <source>spasms need a simulated arm (one chosen, or the patient&apos;s height and mass)</source>
        <translation>les spasmes nécessitent un bras simulé (un bras choisi, ou la taille et la masse du patient)</translation>
    </message>
</context>
<context>
    <name>ulel::storage</name>
    <message>
        <location filename="../app/storage/station_database.cpp" line="34"/>
        <source>&apos;%1&apos; is not a ULEL database (it is not a database file at all); it was not modified</source>
        <translation>« %1 » n&apos;est pas une base de données ULEL (ce n&apos;est pas du tout un fichier de base de données) ; il n&apos;a pas été modifié</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="39"/>
        <source>database &apos;%1&apos; is damaged; restore it from a backup</source>
        <translation>la base de données « %1 » est endommagée ; restaurez-la depuis une sauvegarde</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="43"/>
        <source>database &apos;%1&apos; is read-only; this command writes to it</source>
        <translation>la base de données « %1 » est en lecture seule ; cette commande y écrit</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="48"/>
        <source>cannot open database &apos;%1&apos; (check the path and its permissions)</source>
        <translation>impossible d&apos;ouvrir la base de données « %1 » (vérifiez le chemin et ses droits d&apos;accès)</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="51"/>
        <source>database &apos;%1&apos; is locked by another process; try again</source>
        <translation>la base de données « %1 » est verrouillée par un autre processus ; réessayez</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="54"/>
        <source>database &apos;%1&apos;: the disk is full</source>
        <translation>base de données « %1 » : le disque est plein</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="57"/>
        <source>database &apos;%1&apos;: input/output error</source>
        <translation>base de données « %1 » : erreur d&apos;entrée/sortie</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="60"/>
        <source>database &apos;%1&apos; cannot be used: %2</source>
        <translation>la base de données « %1 » est inutilisable : %2</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="97"/>
        <source>&apos;%1&apos; is not a database file (it is not a regular file)</source>
        <translation>« %1 » n&apos;est pas un fichier de base de données (ce n&apos;est pas un fichier ordinaire)</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="102"/>
        <source>there is no database at &apos;%1&apos;</source>
        <translation>il n&apos;y a pas de base de données à « %1 »</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="118"/>
        <source>database &apos;%1&apos; has schema version %2, older than version %3 of this build, and is read-only: it cannot be upgraded</source>
        <translation>la base de données « %1 » a la version de schéma %2, antérieure à la version %3 de ce logiciel, et elle est en lecture seule : elle ne peut pas être mise à niveau</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="124"/>
        <source>database &apos;%1&apos; is read-only, but it has accounts and every access to its clinical data is recorded in its audit trail; use a writable copy</source>
        <translation>la base de données « %1 » est en lecture seule, mais elle a des comptes et chaque accès à ses données cliniques est consigné dans son journal d&apos;audit ; utilisez une copie modifiable</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="133"/>
        <location filename="../app/storage/station_database.cpp" line="144"/>
        <source>database &apos;%1&apos; is read-only; this command writes to it (nothing was changed)</source>
        <translation>la base de données « %1 » est en lecture seule ; cette commande y écrit (rien n&apos;a été modifié)</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="138"/>
        <source>cannot create the directory of the database &apos;%1&apos;</source>
        <translation>impossible de créer le répertoire de la base de données « %1 »</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="162"/>
        <source>database &apos;%1&apos; is damaged (integrity check: %2); no session is started on it. Restore it from a backup</source>
        <translation>la base de données « %1 » est endommagée (contrôle d&apos;intégrité : %2) ; aucune séance n&apos;y est démarrée. Restaurez-la depuis une sauvegarde</translation>
    </message>
    <message>
        <location filename="../app/storage/station_database.cpp" line="169"/>
        <source>database &apos;%1&apos; is damaged (%2); no session is started on it. Restore it from a backup</source>
        <translation>la base de données « %1 » est endommagée (%2) ; aucune séance n&apos;y est démarrée. Restaurez-la depuis une sauvegarde</translation>
    </message>
</context>
</TS>
