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
</TS>
