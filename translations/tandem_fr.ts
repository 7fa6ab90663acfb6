<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>DecisionText</name>
    <message>
        <source>No cascade found anything.</source>
        <translation>Aucune cascade n&apos;a rien trouvé.</translation>
    </message>
    <message>
        <source>Hit: %1 with %2 neighbours (class: %3)</source>
        <translation>Détection : %1 avec %2 voisins (classe : %3)</translation>
    </message>
    <message>
        <source>passed</source>
        <translation>rempli</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>non rempli</translation>
    </message>
    <message>
        <source>No hit: best is %1. Neighbours %2 &gt; %3: %4. Share of the recent frames %5 % &gt; %6 %: %7.</source>
        <translation>Aucune détection : la meilleure est %1. Voisins %2 &gt; %3 : %4. Part des images récentes %5 % &gt; %6 % : %7.</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
</context>
<context>
    <name>tandem::AnnotationEditor</name>
    <message>
        <source>The dataset&apos;s images with their number of boxes</source>
        <translation>Les images du jeu de données avec leur nombre de boîtes</translation>
    </message>
    <message>
        <source>The label of new boxes and of the selected box: a view class or any text</source>
        <translation>L&apos;étiquette des nouvelles boîtes et de la boîte sélectionnée : une classe de vue ou un texte libre</translation>
    </message>
    <message>
        <source>Lock to the cascades&apos; 50:22</source>
        <translation>Verrouiller sur le 50:22 des cascades</translation>
    </message>
    <message>
        <source>Drawn and resized boxes keep the aspect of the cascades&apos; training window (A)</source>
        <translation>Les boîtes dessinées et redimensionnées gardent les proportions de la fenêtre d&apos;apprentissage des cascades (A)</translation>
    </message>
    <message>
        <source>How many of the following frames the tracker and the detector propagate a box through</source>
        <translation>Sur combien d&apos;images suivantes le suiveur et le détecteur propagent une boîte</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Étiquette</translation>
    </message>
    <message>
        <source>Propagate through</source>
        <translation>Propager sur</translation>
    </message>
    <message>
        <source>Open &amp;Dataset...</source>
        <translation>Ouvrir un &amp;jeu de données...</translation>
    </message>
    <message>
        <source>An imglab XML dataset, to annotate its frames</source>
        <translation>Un jeu de données XML imglab, pour en annoter les images</translation>
    </message>
    <message>
        <source>New Dataset from &amp;Images...</source>
        <translation>Nouveau jeu de données depuis des &amp;images...</translation>
    </message>
    <message>
        <source>New Dataset from &amp;Video...</source>
        <translation>Nouveau jeu de données depuis une &amp;vidéo...</translation>
    </message>
    <message>
        <source>&amp;Save Dataset</source>
        <translation>&amp;Enregistrer le jeu de données</translation>
    </message>
    <message>
        <source>&amp;Close Dataset</source>
        <translation>&amp;Fermer le jeu de données</translation>
    </message>
    <message>
        <source>&amp;Annotation Editor</source>
        <translation>Éditeur d&apos;&amp;annotations</translation>
    </message>
    <message>
        <source>Annotate the frames of a dataset instead of detecting</source>
        <translation>Annoter les images d&apos;un jeu de données au lieu de détecter</translation>
    </message>
    <message>
        <source>&amp;Annotate</source>
        <translation>&amp;Annoter</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>&amp;Previous Image</source>
        <translation>Image &amp;précédente</translation>
    </message>
    <message>
        <source>&amp;Next Image</source>
        <translation>Image &amp;suivante</translation>
    </message>
    <message>
        <source>&amp;Copy Boxes to Next Frame</source>
        <translation>&amp;Copier les boîtes sur l&apos;image suivante</translation>
    </message>
    <message>
        <source>&amp;Track Box Through Following Frames</source>
        <translation>&amp;Suivre la boîte sur les images suivantes</translation>
    </message>
    <message>
        <source>The %1 tracker carries the selected box on; each frame&apos;s box is a proposal</source>
        <translation>Le suiveur %1 emporte la boîte sélectionnée ; la boîte de chaque image est une proposition</translation>
    </message>
    <message>
        <source>Detector Through &amp;Following Frames</source>
        <translation>Détecteur sur les images &amp;suivantes</translation>
    </message>
    <message>
        <source>The detector&apos;s decided window in each following frame, as proposals</source>
        <translation>La fenêtre décidée du détecteur dans chaque image suivante, comme propositions</translation>
    </message>
    <message>
        <source>&amp;Detect on This Frame</source>
        <translation>&amp;Détecter sur cette image</translation>
    </message>
    <message>
        <source>Next &amp;Disagreement</source>
        <translation>&amp;Désaccord suivant</translation>
    </message>
    <message>
        <source>The next frame where annotation and detection disagree</source>
        <translation>L&apos;image suivante où l&apos;annotation et la détection ne concordent pas</translation>
    </message>
    <message>
        <source>&amp;Lock Aspect to 50:22</source>
        <translation>&amp;Verrouiller les proportions sur 50:22</translation>
    </message>
    <message>
        <source>Accept Proposal (Enter)</source>
        <translation>Accepter la proposition (Entrée)</translation>
    </message>
    <message>
        <source>Reject Proposal (Backspace)</source>
        <translation>Rejeter la proposition (Retour arrière)</translation>
    </message>
    <message>
        <source>Delete Box (Delete)</source>
        <translation>Supprimer la boîte (Suppr)</translation>
    </message>
    <message>
        <source>Toggle Ignore (I)</source>
        <translation>Basculer l&apos;ignorance (I)</translation>
    </message>
    <message>
        <source>Open Dataset</source>
        <translation>Ouvrir un jeu de données</translation>
    </message>
    <message>
        <source>Recover Edits</source>
        <translation>Récupérer les modifications</translation>
    </message>
    <message>
        <source>%1 has edits that were not saved (Tandem stopped before saving them). Recover them?</source>
        <translation>%1 a des modifications non enregistrées (Tandem s&apos;est arrêté avant de les enregistrer). Les récupérer ?</translation>
    </message>
    <message>
        <source>Part of the journal could not be read:
%1</source>
        <translation>Une partie du journal n&apos;a pas pu être lue :
%1</translation>
    </message>
    <message>
        <source>Recovered %1 unsaved edits of %2</source>
        <translation>%1 modifications non enregistrées de %2 récupérées</translation>
    </message>
    <message>
        <source>Opened %1: %2 images</source>
        <translation>%1 ouvert : %2 images</translation>
    </message>
    <message>
        <source>New Dataset</source>
        <translation>Nouveau jeu de données</translation>
    </message>
    <message>
        <source>Created %1: %2 images</source>
        <translation>%1 créé : %2 images</translation>
    </message>
    <message>
        <source>Save Dataset</source>
        <translation>Enregistrer le jeu de données</translation>
    </message>
    <message>
        <source>Could not save:
%1</source>
        <translation>Enregistrement impossible :
%1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 enregistré</translation>
    </message>
    <message>
        <source>Unsaved Edits</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <source>Save the edits of %1?</source>
        <translation>Enregistrer les modifications de %1 ?</translation>
    </message>
    <message>
        <source>This dataset has no images.</source>
        <translation>Ce jeu de données n&apos;a pas d&apos;images.</translation>
    </message>
    <message>
        <source>Reading %1...</source>
        <translation>Lecture de %1...</translation>
    </message>
    <message>
        <source>Image %1 of %2: %3
%4 boxes, %5 ignored</source>
        <translation>Image %1 sur %2 : %3
%4 boîtes, %5 ignorées</translation>
    </message>
    <message>
        <source>
%1 proposals: Enter accepts, Backspace rejects</source>
        <translation>
%1 propositions : Entrée accepte, Retour arrière rejette</translation>
    </message>
    <message>
        <source>
Selected: %1x%2 at (%3, %4)</source>
        <translation>
Sélection : %1x%2 en (%3, %4)</translation>
    </message>
    <message>
        <source>No frame after this one where annotation and detection disagree</source>
        <translation>Aucune image après celle-ci où l&apos;annotation et la détection divergent</translation>
    </message>
    <message>
        <source>No next frame to copy the boxes to</source>
        <translation>Pas d&apos;image suivante où copier les boîtes</translation>
    </message>
    <message>
        <source>This frame has no boxes to copy</source>
        <translation>Cette image n&apos;a pas de boîtes à copier</translation>
    </message>
    <message>
        <source>Copy boxes to next frame</source>
        <translation>Copier les boîtes sur l&apos;image suivante</translation>
    </message>
    <message>
        <source>Select the box to track first</source>
        <translation>Sélectionnez d&apos;abord la boîte à suivre</translation>
    </message>
    <message>
        <source>No following frames to track the box through</source>
        <translation>Pas d&apos;images suivantes où suivre la boîte</translation>
    </message>
    <message>
        <source>Tracking the box through %1 frames (%2)...</source>
        <translation>Suivi de la boîte sur %1 images (%2)...</translation>
    </message>
    <message>
        <source>%1 proposed %2 boxes in %3 frames</source>
        <translation>%1 a proposé %2 boîtes sur %3 images</translation>
    </message>
    <message>
        <source>No cascades loaded to detect with</source>
        <translation>Aucune cascade chargée pour détecter</translation>
    </message>
    <message>
        <source>No following frames to detect in</source>
        <translation>Pas d&apos;images suivantes où détecter</translation>
    </message>
    <message>
        <source>Detecting in %1 frames...</source>
        <translation>Détection sur %1 images...</translation>
    </message>
    <message>
        <source>Detection failed: %1</source>
        <translation>Échec de la détection : %1</translation>
    </message>
    <message>
        <source>detector</source>
        <translation>détecteur</translation>
    </message>
    <message>
        <source>Detecting...</source>
        <translation>Détection...</translation>
    </message>
    <message>
        <source>%1: cannot be read as an image</source>
        <translation>%1 : illisible comme image</translation>
    </message>
    <message>
        <source>The detector&apos;s window: %1x%2 at (%3, %4)</source>
        <translation>Fenêtre du détecteur : %1x%2 en (%3, %4)</translation>
    </message>
    <message>
        <source>The detector found nothing here</source>
        <translation>Le détecteur n&apos;a rien trouvé ici</translation>
    </message>
    <message>
        <source>Accept proposal</source>
        <translation>Accepter la proposition</translation>
    </message>
    <message>
        <source>No proposals left</source>
        <translation>Plus aucune proposition</translation>
    </message>
    <message>
        <source>imglab datasets (*.xml);;All files (*)</source>
        <translation>Jeux de données imglab (*.xml);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Image Folder</source>
        <translation>Dossier d&apos;images</translation>
    </message>
    <message>
        <source>imglab datasets (*.xml)</source>
        <translation>Jeux de données imglab (*.xml)</translation>
    </message>
    <message>
        <source>Video File</source>
        <translation>Fichier vidéo</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov *.mjpeg *.webm);;All files (*)</source>
        <translation>Vidéos (*.avi *.mp4 *.mkv *.mov *.mjpeg *.webm);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Folder for the Frames and the Dataset</source>
        <translation>Dossier pour les images et le jeu de données</translation>
    </message>
    <message>
        <source>Writing the frames of %1...</source>
        <translation>Écriture des images de %1...</translation>
    </message>
    <message>
        <source>New Dataset from Video</source>
        <translation>Nouveau jeu de données depuis une vidéo</translation>
    </message>
    <message>
        <source>Still busy with the last propagation or detection</source>
        <translation>Encore occupé par la dernière propagation ou détection</translation>
    </message>
    <message>
        <source>No evaluation to say where annotation and detection disagree (Annotate &gt; Evaluate This Dataset)</source>
        <translation>Aucune évaluation pour dire où l&apos;annotation et la détection divergent (Annoter &gt; Évaluer ce jeu de données)</translation>
    </message>
    <message>
        <source>Tracking</source>
        <translation>Le suivi</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>La détection</translation>
    </message>
    <message>
        <source>Reading the images of %1...</source>
        <translation>Lecture des images de %1...</translation>
    </message>
    <message>
        <source>Reading the images of %1</source>
        <translation>La lecture des images de %1</translation>
    </message>
    <message>
        <source>%1 holds a dataset already. Replace it and its frames?</source>
        <translation>%1 contient déjà un jeu de données. Le remplacer avec ses images ?</translation>
    </message>
    <message>
        <source>Reading the video %1</source>
        <translation>La lecture de la vidéo %1</translation>
    </message>
</context>
<context>
    <name>tandem::AnnotationView</name>
    <message>
        <source>Delete box</source>
        <translation>Supprimer la boîte</translation>
    </message>
    <message>
        <source>Ignore box</source>
        <translation>Ignorer la boîte</translation>
    </message>
    <message>
        <source>Stop ignoring box</source>
        <translation>Ne plus ignorer la boîte</translation>
    </message>
    <message>
        <source>Label box</source>
        <translation>Étiqueter la boîte</translation>
    </message>
    <message>
        <source>Draw box</source>
        <translation>Dessiner une boîte</translation>
    </message>
    <message>
        <source>Move box</source>
        <translation>Déplacer la boîte</translation>
    </message>
    <message>
        <source>Resize box</source>
        <translation>Redimensionner la boîte</translation>
    </message>
    <message>
        <source>Open a dataset to annotate its frames.</source>
        <translation>Ouvrez un jeu de données pour en annoter les images.</translation>
    </message>
    <message>
        <source>ignore</source>
        <translation>ignorée</translation>
    </message>
    <message>
        <source>%1 (ignore)</source>
        <translation>%1 (ignorée)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>%1 - Enter accepts, Backspace rejects</source>
        <translation>%1 - Entrée accepte, Retour arrière rejette</translation>
    </message>
</context>
<context>
    <name>tandem::CaptureStateLabel</name>
    <message>
        <source>camera stalled %1 s</source>
        <translation>caméra bloquée depuis %1 s</translation>
    </message>
</context>
<context>
    <name>tandem::CascadesPanel</name>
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
        <source>All cascades</source>
        <translation>Toutes les cascades</translation>
    </message>
    <message>
        <source>%1x%2 at (%3, %4)</source>
        <translation>%1x%2 en (%3, %4)</translation>
    </message>
    <message>
        <source>%1, score %2</source>
        <translation>%1, score %2</translation>
    </message>
</context>
<context>
    <name>tandem::ConnectDialog</name>
    <message>
        <source>Connect to Wifibot</source>
        <translation>Se connecter à un Wifibot</translation>
    </message>
    <message>
        <source>A Wifibot on its network, or &lt;tt&gt;tandem-cli sim-serve&lt;/tt&gt; (127.0.0.1, port 15020).</source>
        <translation>Un Wifibot sur son réseau, ou &lt;tt&gt;tandem-cli sim-serve&lt;/tt&gt; (127.0.0.1, port 15020).</translation>
    </message>
    <message>
        <source>host name or IP address</source>
        <translation>nom d&apos;hôte ou adresse IP</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>Hôte</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Se connecter</translation>
    </message>
</context>
<context>
    <name>tandem::DetectionView</name>
    <message>
        <source>Open an image to run the cascades on it.</source>
        <translation>Ouvrez une image pour y exécuter les cascades.</translation>
    </message>
    <message>
        <source>&amp;Search Region</source>
        <translation>Zone de &amp;recherche</translation>
    </message>
    <message>
        <source>The part of the frame searched around the last hit (tracking)</source>
        <translation>La partie de l&apos;image cherchée autour de la dernière détection (suivi)</translation>
    </message>
    <message>
        <source>Decided &amp;Class and Yaw</source>
        <translation>&amp;Classe décidée et lacet</translation>
    </message>
    <message>
        <source>The decided view class and the estimated yaw at the decided window</source>
        <translation>La classe de vue décidée et le lacet estimé à la fenêtre décidée</translation>
    </message>
    <message>
        <source>Battery &amp;Colours</source>
        <translation>&amp;Couleurs des batteries</translation>
    </message>
    <message>
        <source>The red and green battery pixels found in the decided window</source>
        <translation>Les pixels rouges et verts des batteries trouvés dans la fenêtre décidée</translation>
    </message>
    <message>
        <source>&amp;Ground Truth</source>
        <translation>&amp;Vérité terrain</translation>
    </message>
    <message>
        <source>The leader&apos;s true box in the simulated world</source>
        <translation>La vraie boîte du meneur dans le monde simulé</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>Zoom &amp;avant</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>Zoom a&amp;rrière</translation>
    </message>
    <message>
        <source>&amp;Fit to Window</source>
        <translation>&amp;Ajuster à la fenêtre</translation>
    </message>
    <message>
        <source>x %1, y %2: RGB %3, %4, %5</source>
        <translation>x %1, y %2 : RVB %3, %4, %5</translation>
    </message>
    <message>
        <source> | representative %1x%2</source>
        <translation> | représentative %1x%2</translation>
    </message>
    <message>
        <source> | raw hit %1x%2</source>
        <translation> | détection brute %1x%2</translation>
    </message>
    <message>
        <source>%1, yaw %2°</source>
        <translation>%1, lacet %2°</translation>
    </message>
    <message>
        <source>%1, yaw unknown</source>
        <translation>%1, lacet inconnu</translation>
    </message>
    <message>
        <source>#%1 %2 cm, yaw %3°</source>
        <translation>#%1 %2 cm, lacet %3°</translation>
    </message>
    <message>
        <source>#%1 %2 cm, yaw unknown</source>
        <translation>#%1 %2 cm, lacet inconnu</translation>
    </message>
</context>
<context>
    <name>tandem::EstimatePlot</name>
    <message>
        <source>raw</source>
        <translation>brute</translation>
    </message>
    <message>
        <source>median + MaxChange</source>
        <translation>médiane + MaxChange</translation>
    </message>
    <message>
        <source>EKF</source>
        <translation>EKF</translation>
    </message>
    <message>
        <source>true</source>
        <translation>vraie</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valeur</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>-</source>
        <translation>-</translation>
    </message>
    <message>
        <source>RMSE against the truth (last %1 s): no truth known</source>
        <translation>REQM par rapport à la vérité (dernières %1 s) : vérité inconnue</translation>
    </message>
    <message>
        <source>RMSE at the detections (last %1 s): raw %2, median %3, EKF %4</source>
        <translation>REQM aux détections (dernières %1 s) : brute %2, médiane %3, EKF %4</translation>
    </message>
</context>
<context>
    <name>tandem::EvaluationPanel</name>
    <message>
        <source>Evaluate a dataset (File &gt; Evaluate Dataset...) to measure the cascades against its boxes.</source>
        <translation>Évaluez un jeu de données (Fichier &gt; Évaluer un jeu de données...) pour mesurer les cascades face à ses boîtes.</translation>
    </message>
    <message>
        <source>Run Again</source>
        <translation>Relancer</translation>
    </message>
    <message>
        <source>Detect again with the window&apos;s current cascades and search settings</source>
        <translation>Détecter à nouveau avec les cascades et les réglages de recherche actuels de la fenêtre</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Track across images</source>
        <translation>Suivre d&apos;une image à l&apos;autre</translation>
    </message>
    <message>
        <source>Search around the last hit as in a video (the next run); off, every image is searched whole and a threshold change is re-decided exactly</source>
        <translation>Chercher autour de la dernière détection comme dans une vidéo (au prochain lancement) ; désactivé, chaque image est cherchée en entier et un changement de seuil est redécidé exactement</translation>
    </message>
    <message>
        <source>Next Error</source>
        <translation>Erreur suivante</translation>
    </message>
    <message>
        <source>Cascade</source>
        <translation>Cascade</translation>
    </message>
    <message>
        <source>TP</source>
        <translation>VP</translation>
    </message>
    <message>
        <source>FP</source>
        <translation>FP</translation>
    </message>
    <message>
        <source>FN</source>
        <translation>FN</translation>
    </message>
    <message>
        <source>TN</source>
        <translation>VN</translation>
    </message>
    <message>
        <source>Precision</source>
        <translation>Précision</translation>
    </message>
    <message>
        <source>Recall</source>
        <translation>Rappel</translation>
    </message>
    <message>
        <source>F</source>
        <translation>F</translation>
    </message>
    <message>
        <source>Each cascade on its own: its representative window when its neighbours exceed min_neighbours</source>
        <translation>Chaque cascade seule : sa fenêtre représentative quand ses voisins dépassent min_neighbours</translation>
    </message>
    <message>
        <source>#</source>
        <translation>N°</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Image</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Erreur</translation>
    </message>
    <message>
        <source>Boxes</source>
        <translation>Boîtes</translation>
    </message>
    <message>
        <source>The frames in error at the current thresholds; click one to open it</source>
        <translation>Les images en erreur aux seuils actuels ; cliquez sur l&apos;une pour l&apos;ouvrir</translation>
    </message>
    <message>
        <source>Frames in error:</source>
        <translation>Images en erreur :</translation>
    </message>
    <message>
        <source>Load cascades first (File &gt; Open Cascade Folder...), then evaluate %1.</source>
        <translation>Chargez d&apos;abord les cascades (Fichier &gt; Ouvrir un dossier de cascades...), puis évaluez %1.</translation>
    </message>
    <message>
        <source>Evaluating %1...</source>
        <translation>Évaluation de %1...</translation>
    </message>
    <message>
        <source>Evaluation of %1 cancelled.</source>
        <translation>Évaluation de %1 annulée.</translation>
    </message>
    <message>
        <source>Evaluation of %1 failed: %2</source>
        <translation>L&apos;évaluation de %1 a échoué : %2</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n image(s), %2 ms per frame</source>
        <translation>
            <numerusform>%1 : %n image, %2 ms par image</numerusform>
            <numerusform>%1 : %n images, %2 ms par image</numerusform>
        </translation>
    </message>
    <message>
        <source>Tracking was on: a threshold change is re-decided from this run&apos;s votes, which the search gathered around the first thresholds&apos; hits. Run again for exact figures.</source>
        <translation>Le suivi était activé : un changement de seuil est redécidé à partir des votes de ce lancement, que la recherche a réunis autour des détections des premiers seuils. Relancez pour des chiffres exacts.</translation>
    </message>
    <message>
        <source>TP %1, FP %2, FN %3, TN %4: precision %5, recall %6, F %7 (min_neighbours %8, min_percentage %9 %)</source>
        <translation>VP %1, FP %2, FN %3, VN %4 : précision %5, rappel %6, F %7 (min_neighbours %8, min_percentage %9 %)</translation>
    </message>
    <message>
        <source>miss and false alarm</source>
        <translation>manqué et fausse alarme</translation>
    </message>
    <message>
        <source>miss</source>
        <translation>manqué</translation>
    </message>
    <message>
        <source>false alarm</source>
        <translation>fausse alarme</translation>
    </message>
    <message>
        <source>%1 (+%2 ignored)</source>
        <translation>%1 (+%2 ignorée(s))</translation>
    </message>
    <message>
        <source>The PR curve</source>
        <translation>La courbe PR</translation>
    </message>
</context>
<context>
    <name>tandem::FollowPanel</name>
    <message>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <source>The distance the follower keeps</source>
        <translation>La distance que garde le suiveur</translation>
    </message>
    <message>
        <source> /s</source>
        <translation> /s</translation>
    </message>
    <message>
        <source>Forward speed per cm of distance error (cm/s per cm)</source>
        <translation>Vitesse d&apos;avance par cm d&apos;erreur de distance (cm/s par cm)</translation>
    </message>
    <message>
        <source>Turn rate per radian of bearing</source>
        <translation>Vitesse de rotation par radian de relèvement</translation>
    </message>
    <message>
        <source>Raw</source>
        <translation>Brute</translation>
    </message>
    <message>
        <source>Median + MaxChange</source>
        <translation>Médiane + MaxChange</translation>
    </message>
    <message>
        <source>EKF</source>
        <translation>EKF</translation>
    </message>
    <message>
        <source>The measurement the controller acts on</source>
        <translation>La mesure sur laquelle agit le régulateur</translation>
    </message>
    <message>
        <source>Off: the follower only estimates and stands still</source>
        <translation>Désactivé : le suiveur ne fait qu&apos;estimer et reste immobile</translation>
    </message>
    <message>
        <source>Set point</source>
        <translation>Consigne</translation>
    </message>
    <message>
        <source>Distance gain</source>
        <translation>Gain de distance</translation>
    </message>
    <message>
        <source>Bearing gain</source>
        <translation>Gain de relèvement</translation>
    </message>
    <message>
        <source>Filter</source>
        <translation>Filtre</translation>
    </message>
    <message>
        <source>Following: click to stop</source>
        <translation>Suivi en cours : cliquer pour arrêter</translation>
    </message>
    <message>
        <source>Stopped: click to follow</source>
        <translation>Arrêté : cliquer pour suivre</translation>
    </message>
    <message>
        <source>Distance error %1 cm, offset %2 cm
Command left %3, right %4 cm/s</source>
        <translation>Erreur de distance %1 cm, décalage %2 cm
Commande gauche %3, droite %4 cm/s</translation>
    </message>
    <message>
        <source>No leader in sight: standing still</source>
        <translation>Aucun meneur en vue : à l&apos;arrêt</translation>
    </message>
    <message>
        <source>Not running</source>
        <translation>À l&apos;arrêt</translation>
    </message>
    <message>
        <source>Leader&apos;s heading (side views)</source>
        <translation>Cap du meneur (vues de côté)</translation>
    </message>
    <message>
        <source>The offset EKF also takes the leader&apos;s sideways speed from the yaw of side views and its estimated speed; off: the paper&apos;s filter</source>
        <translation>L&apos;EKF du décalage tire aussi la vitesse latérale du meneur du lacet des vues de côté et de sa vitesse estimée ; désactivé : le filtre de l&apos;article</translation>
    </message>
    <message>
        <source>Leader speed %1 cm/s</source>
        <translation>Vitesse du meneur %1 cm/s</translation>
    </message>
</context>
<context>
    <name>tandem::FrameCache</name>
    <message>
        <source>%1: cannot be read (%2)</source>
        <translation>%1 : illisible (%2)</translation>
    </message>
</context>
<context>
    <name>tandem::ImageTablePanel</name>
    <message>
        <source>Neighbours of each cascade on each image; click an image to show it</source>
        <translation>Voisins de chaque cascade sur chaque image ; cliquez sur une image pour l&apos;afficher</translation>
    </message>
    <message>
        <source>Export Table as CSV...</source>
        <translation>Exporter le tableau en CSV...</translation>
    </message>
    <message numerus="yes">
        <source>Detecting on %n image(s)...</source>
        <translation>
            <numerusform>Détection sur %n image...</numerusform>
            <numerusform>Détection sur %n images...</numerusform>
        </translation>
    </message>
    <message>
        <source>Detecting: %1 of %2 images done...</source>
        <translation>Détection : %1 images sur %2 traitées...</translation>
    </message>
    <message>
        <source>No table: %1</source>
        <translation>Pas de tableau : %1</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Image</translation>
    </message>
    <message>
        <source>Selected</source>
        <translation>Choisie</translation>
    </message>
    <message>
        <source>Hit</source>
        <translation>Détection</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Classe</translation>
    </message>
    <message>
        <source>cannot be read</source>
        <translation>illisible</translation>
    </message>
    <message>
        <source>%1: %2 neighbours, %3 raw hits</source>
        <translation>%1 : %2 voisins, %3 détections brutes</translation>
    </message>
    <message>
        <source>-</source>
        <translation>-</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <source>%1 images, %2 with a hit; the selected cascade in bold, green when it was a hit.</source>
        <translation>%1 images, %2 avec détection ; la cascade choisie en gras, en vert quand elle a détecté.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; cannot be written: %2</source>
        <translation>Impossible d&apos;écrire « %1 » : %2</translation>
    </message>
    <message>
        <source>Export Table as CSV</source>
        <translation>Exporter le tableau en CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Fichiers CSV (*.csv)</translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation>Exporté vers %1</translation>
    </message>
    <message>
        <source>Open several images (File &gt; Open Images into Table...) to compare the cascades on them.</source>
        <translation>Ouvrez plusieurs images (Fichier &gt; Ouvrir des images dans le tableau...) pour y comparer les cascades.</translation>
    </message>
    <message>
        <source>The image table</source>
        <translation>La table d&apos;images</translation>
    </message>
</context>
<context>
    <name>tandem::LiveRun</name>
    <message>
        <source>%1: a recording is running already</source>
        <translation>%1 : un enregistrement est déjà en cours</translation>
    </message>
    <message>
        <source>%1: the run has ended, nothing to record</source>
        <translation>%1 : la session est terminée, rien à enregistrer</translation>
    </message>
</context>
<context>
    <name>tandem::LiveSession</name>
    <message>
        <source>%1 ended</source>
        <translation>%1 terminé</translation>
    </message>
    <message>
        <source>%1 stopped: %2</source>
        <translation>%1 arrêté : %2</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Direct</translation>
    </message>
    <message>
        <source>%1 stopped:
%2</source>
        <translation>%1 arrêté :
%2</translation>
    </message>
    <message>
        <source>t %1 s | distance true %2, raw %3, EKF %4 cm | offset true %5, EKF %6 cm | yaw true %7°, seen %8° | %9 fps, detection %10 ms, %11 dropped%12</source>
        <translation>t %1 s | distance vraie %2, brute %3, EKF %4 cm | décalage vrai %5, EKF %6 cm | lacet vrai %7°, vu %8° | %9 i/s, détection %10 ms, %11 perdues%12</translation>
    </message>
    <message>
        <source> | recording</source>
        <translation> | enregistrement</translation>
    </message>
</context>
<context>
    <name>tandem::LiveSimulation</name>
    <message>
        <source>Simulated world (%1)</source>
        <translation>Monde simulé (%1)</translation>
    </message>
</context>
<context>
    <name>tandem::MainWindow</name>
    <message>
        <source>Tandem</source>
        <translation>Tandem</translation>
    </message>
    <message>
        <source>Neighbours</source>
        <translation>Voisins</translation>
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
        <source>Simulated world - Tandem</source>
        <translation>Monde simulé - Tandem</translation>
    </message>
    <message>
        <source>Starting the simulated world...</source>
        <translation>Démarrage du monde simulé...</translation>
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
        <source>&amp;Pause Plots</source>
        <translation>&amp;Figer les courbes</translation>
    </message>
    <message>
        <source>Open Source</source>
        <translation>Ouvrir une source</translation>
    </message>
    <message>
        <source>Load cascades first.</source>
        <translation>Chargez d&apos;abord des cascades.</translation>
    </message>
    <message>
        <source>Opening %1...</source>
        <translation>Ouverture de %1...</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Suivi</translation>
    </message>
    <message>
        <source>Recordings &amp;Folder...</source>
        <translation>&amp;Dossier des enregistrements...</translation>
    </message>
    <message>
        <source>Recordings Folder</source>
        <translation>Dossier des enregistrements</translation>
    </message>
    <message>
        <source>&amp;Sources</source>
        <translation>&amp;Sources</translation>
    </message>
    <message>
        <source>Se&amp;ttings</source>
        <translation>&amp;Paramètres</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <source>Image &amp;Folder...</source>
        <translation>&amp;Dossier d&apos;images...</translation>
    </message>
    <message>
        <source>The images of a folder, in name order, a few a second</source>
        <translation>Les images d&apos;un dossier, par ordre de nom, quelques-unes par seconde</translation>
    </message>
    <message>
        <source>&amp;Video File...</source>
        <translation>Fichier &amp;vidéo...</translation>
    </message>
    <message>
        <source>A video file, at its own pace</source>
        <translation>Un fichier vidéo, à son propre rythme</translation>
    </message>
    <message>
        <source>&amp;Camera...</source>
        <translation>&amp;Caméra...</translation>
    </message>
    <message>
        <source>A camera device (Video4Linux)</source>
        <translation>Un périphérique caméra (Video4Linux)</translation>
    </message>
    <message>
        <source>&amp;MJPEG Stream...</source>
        <translation>Flux &amp;MJPEG...</translation>
    </message>
    <message>
        <source>An MJPEG stream over HTTP, e.g. a Wifibot&apos;s camera</source>
        <translation>Un flux MJPEG sur HTTP, par ex. la caméra d&apos;un Wifibot</translation>
    </message>
    <message>
        <source>&amp;Replay Recording...</source>
        <translation>&amp;Rejouer un enregistrement...</translation>
    </message>
    <message>
        <source>A session folder recorded with Record or tandem-cli follow --record</source>
        <translation>Un dossier de session enregistré avec Enregistrer ou tandem-cli follow --record</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>A&amp;rrêter</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Arrêté</translation>
    </message>
    <message>
        <source>Replay Recording</source>
        <translation>Rejouer un enregistrement</translation>
    </message>
    <message>
        <source>Image Folder</source>
        <translation>Dossier d&apos;images</translation>
    </message>
    <message>
        <source>&apos;%1&apos; holds no recording (no telemetry.csv).</source>
        <translation>« %1 » ne contient aucun enregistrement (pas de telemetry.csv).</translation>
    </message>
    <message>
        <source>Video File</source>
        <translation>Fichier vidéo</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov *.mjpeg *.webm);;All files (*)</source>
        <translation>Vidéos (*.avi *.mp4 *.mkv *.mov *.mjpeg *.webm);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Caméra</translation>
    </message>
    <message>
        <source>Camera device number (/dev/videoN):</source>
        <translation>Numéro du périphérique caméra (/dev/videoN) :</translation>
    </message>
    <message>
        <source>MJPEG Stream</source>
        <translation>Flux MJPEG</translation>
    </message>
    <message>
        <source>Stream URL (a Wifibot&apos;s camera: http://ROBOT:8080/?action=stream):</source>
        <translation>URL du flux (caméra d&apos;un Wifibot : http://ROBOT:8080/?action=stream) :</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <source>Tandem will speak %1 from its next start.</source>
        <translation>Tandem parlera %1 dès son prochain démarrage.</translation>
    </message>
    <message>
        <source>The image pixel under the mouse, its colour and the window there</source>
        <translation>Le pixel de l&apos;image sous la souris, sa couleur et la fenêtre à cet endroit</translation>
    </message>
    <message>
        <source>Estimates</source>
        <translation>Estimations</translation>
    </message>
    <message>
        <source>Image Table</source>
        <translation>Tableau d&apos;images</translation>
    </message>
    <message>
        <source>Open &amp;Images into Table...</source>
        <translation>Ouvrir des &amp;images dans le tableau...</translation>
    </message>
    <message>
        <source>Several images into the Image Table: every cascade on each</source>
        <translation>Plusieurs images dans le tableau d&apos;images : chaque cascade sur chacune</translation>
    </message>
    <message>
        <source>Open Image F&amp;older into Table...</source>
        <translation>Ouvrir un d&amp;ossier d&apos;images dans le tableau...</translation>
    </message>
    <message>
        <source>&amp;Export Table as CSV...</source>
        <translation>&amp;Exporter le tableau en CSV...</translation>
    </message>
    <message>
        <source>Distance</source>
        <translation>Distance</translation>
    </message>
    <message>
        <source>cm</source>
        <translation>cm</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Décalage</translation>
    </message>
    <message>
        <source>Open Images</source>
        <translation>Ouvrir des images</translation>
    </message>
    <message>
        <source>Open the cascades first.</source>
        <translation>Ouvrez d&apos;abord les cascades.</translation>
    </message>
    <message>
        <source>Open Image Folder</source>
        <translation>Ouvrir un dossier d&apos;images</translation>
    </message>
    <message>
        <source>Annotation - Tandem</source>
        <translation>Annotation - Tandem</translation>
    </message>
    <message>
        <source>%1[*] - Tandem</source>
        <translation>%1[*] - Tandem</translation>
    </message>
    <message>
        <source>Open Dataset</source>
        <translation>Ouvrir un jeu de données</translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation>Évaluation</translation>
    </message>
    <message>
        <source>Evaluate &amp;Dataset...</source>
        <translation>É&amp;valuer un jeu de données...</translation>
    </message>
    <message>
        <source>Evaluate Dataset</source>
        <translation>Évaluer un jeu de données</translation>
    </message>
    <message>
        <source>imglab datasets (*.xml);;All files (*)</source>
        <translation>Jeux de données imglab (*.xml);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>&amp;Evaluate This Dataset</source>
        <translation>É&amp;valuer ce jeu de données</translation>
    </message>
    <message>
        <source>Evaluate: no dataset is open</source>
        <translation>Évaluer : aucun jeu de données ouvert</translation>
    </message>
    <message>
        <source>%1 loaded into the bank</source>
        <translation>%1 chargée dans la banque</translation>
    </message>
    <message>
        <source>Train Cascade</source>
        <translation>Entraîner une cascade</translation>
    </message>
    <message>
        <source>T&amp;ools</source>
        <translation>&amp;Outils</translation>
    </message>
    <message>
        <source>&amp;Train Cascade...</source>
        <translation>&amp;Entraîner une cascade...</translation>
    </message>
    <message>
        <source>Open Detector &amp;Model...</source>
        <translation>Ouvrir un &amp;modèle de détecteur...</translation>
    </message>
    <message>
        <source>A SIFT + Bag-of-Words + SVM model (tandem-cli train-bow) instead of the cascades</source>
        <translation>Un modèle SIFT + sac de mots + SVM (tandem-cli train-bow) à la place des cascades</translation>
    </message>
    <message>
        <source>Open Detector Model</source>
        <translation>Ouvrir un modèle de détecteur</translation>
    </message>
    <message>
        <source>%1 is not a detector model Tandem can use:
%2</source>
        <translation>%1 n&apos;est pas un modèle de détecteur utilisable par Tandem :
%2</translation>
    </message>
    <message>
        <source>%1: not loaded</source>
        <translation>%1 : non chargé</translation>
    </message>
    <message>
        <source>Detecting with the BoW model %1</source>
        <translation>Détection avec le modèle BoW %1</translation>
    </message>
    <message>
        <source>BoW model %1
SHA-256 %2
%3 visual words, window %4x%5, SVM threshold %6</source>
        <translation>Modèle BoW %1
SHA-256 %2
%3 mots visuels, fenêtre %4x%5, seuil SVM %6</translation>
    </message>
    <message>
        <source>BoW models (*.yml *.yaml);;All files (*)</source>
        <translation>Modèles BoW (*.yml *.yaml);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>BoW model, detection %1 ms</source>
        <translation>Modèle BoW, détection %1 ms</translation>
    </message>
</context>
<context>
    <name>tandem::NeighbourPlot</name>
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
<context>
    <name>tandem::PrCurvePlot</name>
    <message>
        <source>Recall</source>
        <translation>Rappel</translation>
    </message>
    <message>
        <source>Precision</source>
        <translation>Précision</translation>
    </message>
    <message>
        <source>min_neighbours sweep</source>
        <translation>balayage de min_neighbours</translation>
    </message>
    <message>
        <source>current thresholds</source>
        <translation>seuils actuels</translation>
    </message>
</context>
<context>
    <name>tandem::RecordingControl</name>
    <message>
        <source>&amp;Record</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <source>Record the live run as a session folder (frames, telemetry, settings) to replay</source>
        <translation>Enregistrer la session en direct dans un dossier (images, télémesure, réglages) à rejouer</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>Enregistrer</translation>
    </message>
    <message>
        <source>Cannot record:
%1</source>
        <translation>Impossible d&apos;enregistrer :
%1</translation>
    </message>
    <message>
        <source>%1: nothing runs live to record</source>
        <translation>%1 : rien ne tourne en direct à enregistrer</translation>
    </message>
    <message>
        <source>The recording failed:
%1</source>
        <translation>L&apos;enregistrement a échoué :
%1</translation>
    </message>
    <message>
        <source>Recorded to %1</source>
        <translation>Enregistré dans %1</translation>
    </message>
</context>
<context>
    <name>tandem::RobotConnection</name>
    <message>
        <source>Teleoperation</source>
        <translation>Téléopération</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Robot</translation>
    </message>
    <message>
        <source>&amp;Connect to Wifibot...</source>
        <translation>Se &amp;connecter à un Wifibot...</translation>
    </message>
    <message>
        <source>Connect to a Wifibot or to tandem-cli sim-serve over TCP</source>
        <translation>Se connecter à un Wifibot ou à tandem-cli sim-serve par TCP</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>Se &amp;déconnecter</translation>
    </message>
    <message>
        <source>No robot</source>
        <translation>Aucun robot</translation>
    </message>
    <message>
        <source>Robot &gt; Connect to Wifibot...</source>
        <translation>Robot &gt; Se connecter à un Wifibot...</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
</context>
<context>
    <name>tandem::RobotFollowing</name>
    <message>
        <source>&amp;Follow with the Robot</source>
        <translation>&amp;Suivre avec le robot</translation>
    </message>
    <message>
        <source>The connected Wifibot follows the leader its camera (the live source) sees, with the Follow dock&apos;s settings</source>
        <translation>Le Wifibot connecté suit le meneur que voit sa caméra (la source en direct), avec les réglages du panneau Suivi</translation>
    </message>
    <message>
        <source>Follow with the robot: open its camera first (Sources &gt; MJPEG Stream...)</source>
        <translation>Suivre avec le robot : ouvrez d&apos;abord sa caméra (Sources &gt; Flux MJPEG...)</translation>
    </message>
    <message>
        <source>Follow with the robot: connect to it first (Robot menu)</source>
        <translation>Suivre avec le robot : connectez-vous d&apos;abord à lui (menu Robot)</translation>
    </message>
    <message>
        <source>Following with %1</source>
        <translation>Suivi avec %1</translation>
    </message>
</context>
<context>
    <name>tandem::StillDetection</name>
    <message>
        <source>Detecting...</source>
        <translation>Détection...</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>La détection</translation>
    </message>
</context>
<context>
    <name>tandem::TeleopPanel</name>
    <message>
        <source>&amp;Teleoperation on</source>
        <translation>&amp;Téléopération active</translation>
    </message>
    <message>
        <source>Off, keys do nothing; on, they drive the robot while the panel has the keyboard</source>
        <translation>Désactivée, les touches ne font rien ; activée, elles pilotent le robot tant que le panneau a le clavier</translation>
    </message>
    <message>
        <source>Forward speed</source>
        <translation>Vitesse d&apos;avance</translation>
    </message>
    <message>
        <source>Wheel speed forward and back, ticks per 50 ms (at most 360)</source>
        <translation>Vitesse des roues en avant et en arrière, impulsions par 50 ms (360 au plus)</translation>
    </message>
    <message>
        <source>Turn speed</source>
        <translation>Vitesse de virage</translation>
    </message>
    <message>
        <source>How much faster the outer wheel turns than the middle, ticks per 50 ms</source>
        <translation>De combien la roue extérieure tourne plus vite que le milieu, impulsions par 50 ms</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Liaison</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Commande</translation>
    </message>
    <message>
        <source>Wheel speeds</source>
        <translation>Vitesses des roues</translation>
    </message>
    <message>
        <source>Odometry</source>
        <translation>Odométrie</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Batterie</translation>
    </message>
    <message>
        <source>IR</source>
        <translation>IR</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>arrêté</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>Déconnecté</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>Connexion en cours</translation>
    </message>
    <message>
        <source>Connected</source>
        <translation>Connecté</translation>
    </message>
    <message>
        <source>Lost</source>
        <translation>Perdu</translation>
    </message>
    <message>
        <source>left %1, right %2</source>
        <translation>gauche %1, droite %2</translation>
    </message>
    <message>
        <source>no robot</source>
        <translation>aucun robot</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>left %1, right %2 ticks/50 ms</source>
        <translation>gauche %1, droite %2 impulsions/50 ms</translation>
    </message>
    <message>
        <source>left %1, right %2 ticks</source>
        <translation>gauche %1, droite %2 impulsions</translation>
    </message>
    <message>
        <source>%1 V</source>
        <translation>%1 V</translation>
    </message>
    <message>
        <source>front %1 / %2, rear %3 / %4 (left / right)</source>
        <translation>avant %1 / %2, arrière %3 / %4 (gauche / droite)</translation>
    </message>
    <message>
        <source>Teleoperation is off: keys do nothing.</source>
        <translation>La téléopération est désactivée : les touches ne font rien.</translation>
    </message>
    <message>
        <source>Click here to give the keyboard to the robot.</source>
        <translation>Cliquez ici pour donner le clavier au robot.</translation>
    </message>
    <message>
        <source>Hold W/↑ S/↓ to drive, A/← D/→ to turn; release or Space stops.</source>
        <translation>Maintenez W/↑ S/↓ pour rouler, A/← D/→ pour tourner ; relâcher ou Espace arrête.</translation>
    </message>
</context>
<context>
    <name>tandem::ThresholdsPanel</name>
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
        <source>Scale step</source>
        <translation>Pas d&apos;échelle</translation>
    </message>
    <message>
        <source>The image shrinks by this per scale step (the paper&apos;s 0.95; the scale factor is its inverse)</source>
        <translation>L&apos;image est réduite de ce facteur à chaque pas d&apos;échelle (0,95 dans l&apos;article ; le facteur d&apos;échelle est son inverse)</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>cascade&apos;s window</source>
        <translation>fenêtre de la cascade</translation>
    </message>
    <message>
        <source>Smallest window width searched</source>
        <translation>Plus petite largeur de fenêtre cherchée</translation>
    </message>
    <message>
        <source>Min width</source>
        <translation>Largeur min.</translation>
    </message>
    <message>
        <source>Tracking margin</source>
        <translation>Marge de suivi</translation>
    </message>
    <message>
        <source>Tracking searches the last window grown on each side by this many of its sizes</source>
        <translation>Le suivi cherche dans la dernière fenêtre agrandie de chaque côté de ce nombre de ses tailles</translation>
    </message>
    <message>
        <source>A window is a candidate when its SVM score exceeds this (the model&apos;s own threshold at first)</source>
        <translation>Une fenêtre est candidate quand son score SVM dépasse cette valeur (d&apos;abord le seuil du modèle)</translation>
    </message>
    <message>
        <source>SVM threshold</source>
        <translation>Seuil SVM</translation>
    </message>
    <message>
        <source>A BoW model searches at its own scales</source>
        <translation>Un modèle BoW cherche à ses propres échelles</translation>
    </message>
    <message>
        <source>frames it detected in</source>
        <translation>images où elle a détecté</translation>
    </message>
    <message>
        <source>frames it was selected in</source>
        <translation>images où elle a été choisie</translation>
    </message>
    <message>
        <source>Which of the recent frames count for the selected cascade&apos;s percentage: those in which it detected (more than min neighbours), or those in which it was selected</source>
        <translation>Quelles images récentes comptent pour le pourcentage de la cascade choisie : celles où elle a détecté (plus de voisins que le minimum), ou celles où elle a été choisie</translation>
    </message>
    <message>
        <source>History counts</source>
        <translation>L&apos;historique compte</translation>
    </message>
    <message>
        <source>Auto gain</source>
        <translation>Gain auto</translation>
    </message>
    <message>
        <source>Brighten a dark frame: one gain takes its 99th-percentile grey level to white, at most 4x (finds more leaders in dim light)</source>
        <translation>Éclaircit une image sombre : un seul gain amène son 99e centile de gris au blanc, 4x au plus (trouve plus de meneurs en lumière faible)</translation>
    </message>
    <message>
        <source>Equalise</source>
        <translation>Égaliser</translation>
    </message>
    <message>
        <source>Equalise the grey frame&apos;s histogram before the search</source>
        <translation>Égalise l&apos;histogramme de l&apos;image en gris avant la recherche</translation>
    </message>
    <message>
        <source>Grey frame</source>
        <translation>Image en gris</translation>
    </message>
</context>
<context>
    <name>tandem::TimePlot</name>
    <message>
        <source>Time (s)</source>
        <translation>Temps (s)</translation>
    </message>
</context>
<context>
    <name>tandem::TrainCascadePanel</name>
    <message>
        <source>an imglab dataset (.xml)</source>
        <translation>un jeu de données imglab (.xml)</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Parcourir...</translation>
    </message>
    <message>
        <source>Dataset</source>
        <translation>Jeu de données</translation>
    </message>
    <message>
        <source>Every box, any label</source>
        <translation>Toutes les boîtes, toute étiquette</translation>
    </message>
    <message>
        <source>Boxes with these labels:</source>
        <translation>Boîtes portant ces étiquettes :</translation>
    </message>
    <message>
        <source>Wifibot %1 (its view classes)</source>
        <translation>Wifibot %1 (ses classes de vue)</translation>
    </message>
    <message>
        <source>person, robot_a</source>
        <translation>person, robot_a</translation>
    </message>
    <message>
        <source>Positives</source>
        <translation>Positifs</translation>
    </message>
    <message>
        <source>Window (px)</source>
        <translation>Fenêtre (px)</translation>
    </message>
    <message>
        <source>Haar</source>
        <translation>Haar</translation>
    </message>
    <message>
        <source>LBP</source>
        <translation>LBP</translation>
    </message>
    <message>
        <source>stages</source>
        <translation>étages</translation>
    </message>
    <message>
        <source>positives</source>
        <translation>positifs</translation>
    </message>
    <message>
        <source>negatives per stage</source>
        <translation>négatifs par étage</translation>
    </message>
    <message>
        <source>Training</source>
        <translation>Entraînement</translation>
    </message>
    <message>
        <source>the dataset&apos;s frames without boxes</source>
        <translation>les images du jeu sans boîte</translation>
    </message>
    <message>
        <source>Add Folder...</source>
        <translation>Ajouter un dossier...</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Retirer</translation>
    </message>
    <message>
        <source>Negatives</source>
        <translation>Négatifs</translation>
    </message>
    <message>
        <source>Images of the dataset kept out of training, chosen before it starts, to measure the cascade on</source>
        <translation>Images du jeu tenues hors de l&apos;entraînement, choisies avant qu&apos;il commence, pour mesurer la cascade</translation>
    </message>
    <message>
        <source>Held out</source>
        <translation>Tenu à part</translation>
    </message>
    <message>
        <source>the cascade to write (.xml)</source>
        <translation>la cascade à écrire (.xml)</translation>
    </message>
    <message>
        <source>Cascade</source>
        <translation>Cascade</translation>
    </message>
    <message>
        <source>Train</source>
        <translation>Entraîner</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Reprendre</translation>
    </message>
    <message>
        <source>Continue from the checkpoint of the stages trained so far</source>
        <translation>Reprendre au point de reprise des étages déjà entraînés</translation>
    </message>
    <message>
        <source>Load into Bank</source>
        <translation>Charger dans la banque</translation>
    </message>
    <message>
        <source>not started</source>
        <translation>pas commencé</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Étage</translation>
    </message>
    <message>
        <source>Weak</source>
        <translation>Faibles</translation>
    </message>
    <message>
        <source>Hit rate</source>
        <translation>Taux de réussite</translation>
    </message>
    <message>
        <source>False alarm</source>
        <translation>Fausse alarme</translation>
    </message>
    <message>
        <source>Negatives accepted</source>
        <translation>Négatifs acceptés</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Temps (s)</translation>
    </message>
    <message>
        <source>Name the dataset to train from.</source>
        <translation>Indiquez le jeu de données d&apos;entraînement.</translation>
    </message>
    <message>
        <source>Name the cascade file to write.</source>
        <translation>Indiquez le fichier de cascade à écrire.</translation>
    </message>
    <message>
        <source>Name the labels of the boxes to train on.</source>
        <translation>Indiquez les étiquettes des boîtes à entraîner.</translation>
    </message>
    <message>
        <source>The window may cover at most 2500 pixels (50x50).</source>
        <translation>La fenêtre peut couvrir au plus 2500 pixels (50x50).</translation>
    </message>
    <message>
        <source>reading the dataset...</source>
        <translation>lecture du jeu de données...</translation>
    </message>
    <message>
        <source>Resuming %1 from its checkpoint</source>
        <translation>Reprise de %1 depuis son point de reprise</translation>
    </message>
    <message>
        <source>Training %1 from %2</source>
        <translation>Entraînement de %1 depuis %2</translation>
    </message>
    <message>
        <source>%1 positive boxes, %2 samples, %3 background images</source>
        <translation>%1 boîtes positives, %2 échantillons, %3 images de fond</translation>
    </message>
    <message numerus="yes">
        <source>%n image(s) held out: %1</source>
        <translation>
            <numerusform>%n image tenue à part : %1</numerusform>
            <numerusform>%n images tenues à part : %1</numerusform>
        </translation>
    </message>
    <message>
        <source>stage 1...</source>
        <translation>étage 1...</translation>
    </message>
    <message>
        <source>cancelling...</source>
        <translation>annulation...</translation>
    </message>
    <message>
        <source>Cancelled: the stages finished so far stay in the checkpoint.</source>
        <translation>Annulé : les étages terminés restent dans le point de reprise.</translation>
    </message>
    <message>
        <source>resumed</source>
        <translation>repris</translation>
    </message>
    <message>
        <source>, about %1 left</source>
        <translation>, encore environ %1</translation>
    </message>
    <message>
        <source>%1 / %2 stages%3</source>
        <translation>%1 / %2 étages%3</translation>
    </message>
    <message>
        <source>Training cancelled: %1. Resume continues from the checkpoint.</source>
        <translation>Entraînement annulé : %1. Reprendre repart du point de reprise.</translation>
    </message>
    <message>
        <source>Training failed: %1</source>
        <translation>L&apos;entraînement a échoué : %1</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>échec</translation>
    </message>
    <message numerus="yes">
        <source>done: %n stage(s) in %1</source>
        <translation>
            <numerusform>terminé : %n étage en %1</numerusform>
            <numerusform>terminé : %n étages en %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Wrote %1: %n stage(s).</source>
        <translation>
            <numerusform>%1 écrite : %n étage.</numerusform>
            <numerusform>%1 écrite : %n étages.</numerusform>
        </translation>
    </message>
    <message>
        <source>The held-out evaluation failed: %1</source>
        <translation>La mesure sur les images tenues à part a échoué : %1</translation>
    </message>
    <message>
        <source>Train from Dataset</source>
        <translation>Entraîner depuis un jeu de données</translation>
    </message>
    <message>
        <source>imglab datasets (*.xml)</source>
        <translation>Jeux de données imglab (*.xml)</translation>
    </message>
    <message>
        <source>Cascade to Write</source>
        <translation>Cascade à écrire</translation>
    </message>
    <message>
        <source>OpenCV cascades (*.xml)</source>
        <translation>Cascades OpenCV (*.xml)</translation>
    </message>
    <message>
        <source>Negatives: Image Folder</source>
        <translation>Négatifs : dossier d&apos;images</translation>
    </message>
    <message numerus="yes">
        <source>On the %n held-out image(s): %1.</source>
        <translation>
            <numerusform>Sur %n image tenue à part : %1.</numerusform>
            <numerusform>Sur les %n images tenues à part : %1.</numerusform>
        </translation>
    </message>
</context>
</TS>
