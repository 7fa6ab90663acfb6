<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>tandem::DetectionView</name>
    <message>
        <source>Open an image to run the cascades on it.</source>
        <translation>Ouvrez une image pour y exécuter les cascades.</translation>
    </message>
</context>
<context>
    <name>tandem::MainWindow</name>
    <message>
        <source>Tandem</source>
        <translation>Tandem</translation>
    </message>
    <message>
        <source>Draw the windows of one cascade or of all</source>
        <translation>Dessiner les fenêtres d&apos;une cascade ou de toutes</translation>
    </message>
    <message>
        <source>Cascade</source>
        <translation>Cascade</translation>
    </message>
    <message>
        <source>Raw hits</source>
        <translation>Détections brutes</translation>
    </message>
    <message>
        <source>Neighbours</source>
        <translation>Voisins</translation>
    </message>
    <message>
        <source>Representative</source>
        <translation>Représentant</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Afficher :</translation>
    </message>
    <message>
        <source>Cascades</source>
        <translation>Cascades</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>&amp;Open Image...</source>
        <translation>&amp;Ouvrir une image...</translation>
    </message>
    <message>
        <source>Open Cascade &amp;Folder...</source>
        <translation>Ouvrir un &amp;dossier de cascades...</translation>
    </message>
    <message>
        <source>Open Cascade &amp;Files...</source>
        <translation>Ouvrir des fic&amp;hiers de cascades...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>&amp;Raw Hits</source>
        <translation>Détections &amp;brutes</translation>
    </message>
    <message>
        <source>Re&amp;presentative Windows</source>
        <translation>Fenêtres &amp;représentatives</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Ai&amp;de</translation>
    </message>
    <message>
        <source>&amp;About Tandem</source>
        <translation>À &amp;propos de Tandem</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principale</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Prêt</translation>
    </message>
    <message>
        <source>Some cascades could not be loaded:
%1</source>
        <translation>Certaines cascades n&apos;ont pas pu être chargées :
%1</translation>
    </message>
    <message>
        <source>All cascades</source>
        <translation>Toutes les cascades</translation>
    </message>
    <message>
        <source>Open Image</source>
        <translation>Ouvrir une image</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an image Tandem can read.</source>
        <translation>« %1 » n&apos;est pas une image que Tandem sait lire.</translation>
    </message>
    <message>
        <source>%1 - Tandem</source>
        <translation>%1 - Tandem</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.pgm *.ppm *.webp)</source>
        <translation>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.pgm *.ppm *.webp)</translation>
    </message>
    <message>
        <source>Open Cascade Folder</source>
        <translation>Ouvrir un dossier de cascades</translation>
    </message>
    <message>
        <source>Open Cascade Files</source>
        <translation>Ouvrir des fichiers de cascades</translation>
    </message>
    <message>
        <source>OpenCV cascades (*.xml)</source>
        <translation>Cascades OpenCV (*.xml)</translation>
    </message>
    <message>
        <source>Detecting...</source>
        <translation>Détection...</translation>
    </message>
    <message>
        <source>%1x%2 at (%3, %4)</source>
        <translation>%1x%2 en (%3, %4)</translation>
    </message>
    <message>
        <source>Hit: %1 with %2 neighbours (class: %3)</source>
        <translation>Détection : %1 avec %2 voisins (classe : %3)</translation>
    </message>
    <message>
        <source>No hit: best is %1 with %2 neighbours, not more than %3</source>
        <translation>Aucune détection : la meilleure est %1 avec %2 voisins, pas plus de %3</translation>
    </message>
    <message>
        <source>No cascade found anything.</source>
        <translation>Aucune cascade n&apos;a rien trouvé.</translation>
    </message>
    <message>
        <source>%1 cascades, detection %2 ms</source>
        <translation>Cascades : %1, détection %2 ms</translation>
    </message>
    <message>
        <source>About Tandem</source>
        <translation>À propos de Tandem</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Tandem %1&lt;/h3&gt;&lt;p&gt;A workbench for visual leader-follower tracking of mobile robots: five Haar cascades, distance and offset, extended Kalman filters and following.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Tandem %1&lt;/h3&gt;&lt;p&gt;Un atelier pour le suivi visuel meneur-suiveur de robots mobiles : cinq cascades de Haar, distance et décalage, filtres de Kalman étendus et suivi.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Simulation ended</source>
        <translation>Simulation terminée</translation>
    </message>
    <message>
        <source>Simulation stopped: %1</source>
        <translation>Simulation arrêtée : %1</translation>
    </message>
    <message>
        <source>Simulated world - Tandem</source>
        <translation>Monde simulé - Tandem</translation>
    </message>
    <message>
        <source>Starting the simulated world...</source>
        <translation>Démarrage du monde simulé...</translation>
    </message>
    <message>
        <source>t %1 s | distance true %2, raw %3, EKF %4 cm | offset true %5, EKF %6 cm | yaw true %7°, seen %8° | %9 fps, detection %10 ms, %11 dropped</source>
        <translation>t %1 s | distance vraie %2, brute %3, EKF %4 cm | décalage vrai %5, EKF %6 cm | lacet vrai %7°, vu %8° | %9 i/s, détection %10 ms, %11 perdues</translation>
    </message>
    <message>
        <source>&amp;Simulated World</source>
        <translation>Monde &amp;simulé</translation>
    </message>
    <message>
        <source>The leader circling, the follower following it, live</source>
        <translation>Le meneur tourne en rond, le suiveur le suit, en direct</translation>
    </message>
    <message>
        <source>Thresholds</source>
        <translation>Seuils</translation>
    </message>
    <message>
        <source>Min neighbours</source>
        <translation>Voisins min.</translation>
    </message>
    <message>
        <source>A cascade detects when its neighbours are more than this</source>
        <translation>Une cascade détecte quand ses voisins sont plus nombreux que cela</translation>
    </message>
    <message>
        <source>Min percentage</source>
        <translation>Pourcentage min.</translation>
    </message>
    <message>
        <source>Share of the recent frames in which the cascade must have been the candidate</source>
        <translation>Part des images récentes où la cascade doit avoir été la candidate</translation>
    </message>
    <message>
        <source>How many recent frames the percentage looks at</source>
        <translation>Nombre d&apos;images récentes sur lesquelles porte le pourcentage</translation>
    </message>
    <message>
        <source>History (frames)</source>
        <translation>Historique (images)</translation>
    </message>
    <message>
        <source>&amp;Pause Plots</source>
        <translation>&amp;Figer les courbes</translation>
    </message>
</context>
<context>
    <name>tandem::NeighbourPlot</name>
    <message>
        <source>Time (s)</source>
        <translation>Temps (s)</translation>
    </message>
    <message>
        <source>Neighbours</source>
        <translation>Voisins</translation>
    </message>
    <message>
        <source>min_neighbours</source>
        <translation>voisins min.</translation>
    </message>
    <message>
        <source>hit</source>
        <translation>détection</translation>
    </message>
</context>
</TS>
