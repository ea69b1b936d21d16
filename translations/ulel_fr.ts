<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>ulel</name>
    <message>
        <location filename="../app/main.cpp" line="24"/>
        <source>Evaluate the dynamic model (tau, M, C, G) at one state, as JSON.</source>
        <translation>Évaluer le modèle dynamique (tau, M, C, G) en un état, en JSON.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="27"/>
        <source>Run the simulated plant closed-loop in lockstep and print tracking figures.</source>
        <translation>Simuler le système en boucle fermée, pas à pas, et afficher les indicateurs de suivi.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="31"/>
        <source>Reproduce the thesis&apos;s experiments in simulation, beside the thesis&apos;s numbers.</source>
        <translation>Reproduire en simulation les expériences de la thèse, à côté de ses résultats.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="35"/>
        <source>Identify the dynamic parameters on the simulated plant (online or least squares).</source>
        <translation>Identifier les paramètres dynamiques sur le système simulé (en ligne ou moindres carrés).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="37"/>
        <source>Add, edit, archive, restore, list and show patients.</source>
        <translation>Ajouter, modifier, archiver, restaurer, lister et afficher les patients.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="38"/>
        <source>Prescribe, import, export, list and show exercise protocols.</source>
        <translation>Prescrire, importer, exporter, lister et afficher les protocoles d&apos;exercice.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="40"/>
        <source>Run a therapy session and record it.</source>
        <translation>Mener une séance de rééducation et l&apos;enregistrer.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="42"/>
        <source>Print a patient&apos;s progress report.</source>
        <translation>Afficher le bilan de progression d&apos;un patient.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="43"/>
        <source>Simulate three CANopen EPOS4 drives on a CAN interface.</source>
        <translation>Simuler trois variateurs CANopen EPOS4 sur une interface CAN.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="45"/>
        <source>Check the CANopen drives on a CAN interface.</source>
        <translation>Vérifier les variateurs CANopen d&apos;une interface CAN.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="48"/>
        <source>Demo patient and protocol, one real-time simulated session, and the report.</source>
        <translation>Patient et protocole de démonstration, une séance simulée en temps réel, et le bilan.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="50"/>
        <source>Accounts: add, list, disable, enable, passwd, policy.</source>
        <translation>Comptes : ajouter, lister, désactiver, réactiver, mot de passe, règle de verrouillage.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="52"/>
        <source>The audit trail: list, export (CSV), verify (admins).</source>
        <translation>Journal d&apos;audit : lister, exporter (CSV), vérifier (administrateurs).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="57"/>
        <source>Usage: ulel &lt;command&gt; [options]</source>
        <translation>Utilisation : ulel &lt;commande&gt; [options]</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="58"/>
        <source>The ULEL upper-limb exoskeleton therapy station.</source>
        <translation>Poste de rééducation avec l&apos;exosquelette de membre supérieur ULEL.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="59"/>
        <source>Commands:</source>
        <translation>Commandes :</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="65"/>
        <source>Run &apos;ulel &lt;command&gt; --help&apos; for a command&apos;s options.</source>
        <translation>« ulel &lt;commande&gt; --help » donne les options d&apos;une commande.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="112"/>
        <source>ulel: unknown command &apos;%1&apos;</source>
        <translation>ulel : commande inconnue « %1 »</translation>
    </message>
</context>
<context>
    <name>ulel::event</name>
    <message>
        <location filename="../app/text/event_text.cpp" line="27"/>
        <source>idle</source>
        <translation>au repos</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="28"/>
        <source>pre-checks</source>
        <translation>vérifications</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="29"/>
        <source>ramp-in</source>
        <translation>montée en charge</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="30"/>
        <source>exercise</source>
        <translation>exercice</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="31"/>
        <source>paused</source>
        <translation>en pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="32"/>
        <source>ramp-out</source>
        <translation>retour</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="33"/>
        <source>completed</source>
        <translation>terminée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="34"/>
        <source>stopping</source>
        <translation>arrêt en cours</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="35"/>
        <source>stopped</source>
        <translation>arrêtée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="36"/>
        <source>faulted</source>
        <translation>en défaut</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="39"/>
        <source>start</source>
        <translation>démarrer</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="40"/>
        <source>pause</source>
        <translation>pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="41"/>
        <source>resume</source>
        <translation>reprendre</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="42"/>
        <source>stop</source>
        <translation>arrêter</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="43"/>
        <source>emergency stop</source>
        <translation>arrêt d’urgence</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="46"/>
        <source>the session has not started yet</source>
        <translation>la séance n’a pas encore commencé</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="47"/>
        <source>the session has already started</source>
        <translation>la séance a déjà commencé</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="48"/>
        <source>the session is not paused</source>
        <translation>la séance n’est pas en pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="49"/>
        <source>the session is already paused</source>
        <translation>la séance est déjà en pause</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="50"/>
        <source>the arm is not moving yet</source>
        <translation>le bras ne bouge pas encore</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="51"/>
        <source>the session is already stopping</source>
        <translation>la séance est déjà en cours d’arrêt</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="52"/>
        <source>the session has ended</source>
        <translation>la séance est terminée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="53"/>
        <source>too many commands at once</source>
        <translation>trop de commandes à la fois</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="56"/>
        <source>shoulder</source>
        <translation>épaule</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="57"/>
        <source>elbow</source>
        <translation>coude</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="58"/>
        <source>wrist</source>
        <translation>poignet</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="62"/>
        <source>arm</source>
        <translation>bras</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="72"/>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="75"/>
        <source>Command: %1</source>
        <translation>Commande : %1</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="77"/>
        <source>Command refused: %1 (%2)</source>
        <translation>Commande refusée : %1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="80"/>
        <source>Range of motion exceeded on the %1: %2° (limit %3°)</source>
        <translation>Amplitude de mouvement dépassée (%1) : %2° (limite %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="83"/>
        <source>Speed limit exceeded on the %1: %2°/s (limit %3°/s)</source>
        <translation>Vitesse maximale dépassée (%1) : %2°/s (limite %3°/s)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="86"/>
        <source>Torque limit exceeded on the %1: %2 N·m (limit %3 N·m)</source>
        <translation>Couple maximal dépassé (%1) : %2 N·m (limite %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="89"/>
        <source>Tracking error too large on the %1: %2° (limit %3°)</source>
        <translation>Erreur de suivi trop grande (%1) : %2° (limite %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="92"/>
        <source>Interaction torque too large on the %1: %2 N·m (limit %3 N·m)</source>
        <translation>Couple d’interaction trop élevé (%1) : %2 N·m (limite %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="95"/>
        <source>Control cycle late: %1 ms (limit %2 ms)</source>
        <translation>Cycle de commande en retard : %1 ms (limite %2 ms)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="98"/>
        <source>Torque command limited on the %1 (limit %2 N·m)</source>
        <translation>Commande de couple limitée (%1) (limite %2 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="101"/>
        <source>Spasm on the %1: %2 N·m (threshold %3 N·m)</source>
        <translation>Spasme (%1) : %2 N·m (seuil %3 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="104"/>
        <source>; spasm limit reached, session stopped</source>
        <translation> ; nombre maximal de spasmes atteint, séance arrêtée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="107"/>
        <source>Spasm on the %1 subsided (peak %2 N·m)</source>
        <translation>Spasme (%1) apaisé (pic %2 N·m)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="110"/>
        <source>Spasm on the %1 did not subside: session stopped</source>
        <translation>Spasme (%1) persistant : séance arrêtée</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="113"/>
        <source>Pre-checks failed: the %1 is %2° from the start position (tolerance %3°)</source>
        <translation>Échec des vérifications : %1 à %2° de la position de départ (tolérance %3°)</translation>
    </message>
    <message>
        <location filename="../app/text/event_text.cpp" line="117"/>
        <source>Maximum session length reached (%1 s): controlled stop</source>
        <translation>Durée maximale de séance atteinte (%1 s) : arrêt contrôlé</translation>
    </message>
</context>
</TS>
