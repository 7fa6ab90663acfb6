<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="hr_HR">
<context>
    <name>DecisionText</name>
    <message>
        <source>No cascade found anything.</source>
        <translation>Nijedna kaskada nije ništa pronašla.</translation>
    </message>
    <message>
        <source>Hit: %1 with %2 neighbours (class: %3)</source>
        <translation>Pogodak: %1 s %2 susjeda (klasa: %3)</translation>
    </message>
    <message>
        <source>passed</source>
        <translation>zadovoljeno</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>nije zadovoljeno</translation>
    </message>
    <message>
        <source>No hit: best is %1. Neighbours %2 &gt; %3: %4. Share of the recent frames %5 % &gt; %6 %: %7.</source>
        <translation>Nema pogotka: najbolja je %1. Susjedi %2 &gt; %3: %4. Udio nedavnih slika %5 % &gt; %6 %: %7.</translation>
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
        <translation>Slike skupa podataka s brojem okvira</translation>
    </message>
    <message>
        <source>The label of new boxes and of the selected box: a view class or any text</source>
        <translation>Oznaka novih okvira i odabranog okvira: klasa pogleda ili bilo koji tekst</translation>
    </message>
    <message>
        <source>Lock to the cascades&apos; 50:22</source>
        <translation>Zaključaj na omjer kaskada 50:22</translation>
    </message>
    <message>
        <source>Drawn and resized boxes keep the aspect of the cascades&apos; training window (A)</source>
        <translation>Nacrtani i promijenjeni okviri zadržavaju omjer prozora za učenje kaskada (A)</translation>
    </message>
    <message>
        <source>How many of the following frames the tracker and the detector propagate a box through</source>
        <translation>Kroz koliko sljedećih slika pratitelj i detektor prenose okvir</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>Oznaka</translation>
    </message>
    <message>
        <source>Propagate through</source>
        <translation>Prenesi kroz</translation>
    </message>
    <message>
        <source>Open &amp;Dataset...</source>
        <translation>Otvori &amp;skup podataka...</translation>
    </message>
    <message>
        <source>An imglab XML dataset, to annotate its frames</source>
        <translation>Skup podataka imglab XML, za označavanje njegovih slika</translation>
    </message>
    <message>
        <source>New Dataset from &amp;Images...</source>
        <translation>Novi skup podataka iz &amp;slika...</translation>
    </message>
    <message>
        <source>New Dataset from &amp;Video...</source>
        <translation>Novi skup podataka iz &amp;videa...</translation>
    </message>
    <message>
        <source>&amp;Save Dataset</source>
        <translation>&amp;Spremi skup podataka</translation>
    </message>
    <message>
        <source>&amp;Close Dataset</source>
        <translation>&amp;Zatvori skup podataka</translation>
    </message>
    <message>
        <source>&amp;Annotation Editor</source>
        <translation>&amp;Uređivač oznaka</translation>
    </message>
    <message>
        <source>Annotate the frames of a dataset instead of detecting</source>
        <translation>Označavanje slika skupa podataka umjesto detekcije</translation>
    </message>
    <message>
        <source>&amp;Annotate</source>
        <translation>&amp;Označavanje</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Poništi</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Ponovi</translation>
    </message>
    <message>
        <source>&amp;Previous Image</source>
        <translation>&amp;Prethodna slika</translation>
    </message>
    <message>
        <source>&amp;Next Image</source>
        <translation>&amp;Sljedeća slika</translation>
    </message>
    <message>
        <source>&amp;Copy Boxes to Next Frame</source>
        <translation>&amp;Kopiraj okvire na sljedeću sliku</translation>
    </message>
    <message>
        <source>&amp;Track Box Through Following Frames</source>
        <translation>&amp;Prati okvir kroz sljedeće slike</translation>
    </message>
    <message>
        <source>The %1 tracker carries the selected box on; each frame&apos;s box is a proposal</source>
        <translation>Pratitelj %1 prenosi odabrani okvir dalje; okvir svake slike je prijedlog</translation>
    </message>
    <message>
        <source>Detector Through &amp;Following Frames</source>
        <translation>Detektor kroz &amp;sljedeće slike</translation>
    </message>
    <message>
        <source>The detector&apos;s decided window in each following frame, as proposals</source>
        <translation>Odlučeni prozor detektora u svakoj sljedećoj slici, kao prijedlozi</translation>
    </message>
    <message>
        <source>&amp;Detect on This Frame</source>
        <translation>&amp;Detektiraj na ovoj slici</translation>
    </message>
    <message>
        <source>Next &amp;Disagreement</source>
        <translation>Sljedeće &amp;neslaganje</translation>
    </message>
    <message>
        <source>The next frame where annotation and detection disagree</source>
        <translation>Sljedeća slika na kojoj se oznaka i detekcija ne slažu</translation>
    </message>
    <message>
        <source>&amp;Lock Aspect to 50:22</source>
        <translation>&amp;Zaključaj omjer na 50:22</translation>
    </message>
    <message>
        <source>Accept Proposal (Enter)</source>
        <translation>Prihvati prijedlog (Enter)</translation>
    </message>
    <message>
        <source>Reject Proposal (Backspace)</source>
        <translation>Odbaci prijedlog (Backspace)</translation>
    </message>
    <message>
        <source>Delete Box (Delete)</source>
        <translation>Obriši okvir (Delete)</translation>
    </message>
    <message>
        <source>Toggle Ignore (I)</source>
        <translation>Uključi/isključi zanemarivanje (I)</translation>
    </message>
    <message>
        <source>Open Dataset</source>
        <translation>Otvori skup podataka</translation>
    </message>
    <message>
        <source>Recover Edits</source>
        <translation>Vrati izmjene</translation>
    </message>
    <message>
        <source>%1 has edits that were not saved (Tandem stopped before saving them). Recover them?</source>
        <translation>%1 ima izmjene koje nisu spremljene (Tandem se zaustavio prije spremanja). Vratiti ih?</translation>
    </message>
    <message>
        <source>Part of the journal could not be read:
%1</source>
        <translation>Dio dnevnika nije moguće pročitati:
%1</translation>
    </message>
    <message>
        <source>Recovered %1 unsaved edits of %2</source>
        <translation>Vraćeno %1 nespremljenih izmjena datoteke %2</translation>
    </message>
    <message>
        <source>Opened %1: %2 images</source>
        <translation>Otvoreno %1: %2 slika</translation>
    </message>
    <message>
        <source>New Dataset</source>
        <translation>Novi skup podataka</translation>
    </message>
    <message>
        <source>Created %1: %2 images</source>
        <translation>Stvoreno %1: %2 slika</translation>
    </message>
    <message>
        <source>Save Dataset</source>
        <translation>Spremi skup podataka</translation>
    </message>
    <message>
        <source>Could not save:
%1</source>
        <translation>Spremanje nije uspjelo:
%1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Spremljeno %1</translation>
    </message>
    <message>
        <source>Unsaved Edits</source>
        <translation>Nespremljene izmjene</translation>
    </message>
    <message>
        <source>Save the edits of %1?</source>
        <translation>Spremiti izmjene datoteke %1?</translation>
    </message>
    <message>
        <source>This dataset has no images.</source>
        <translation>Ovaj skup podataka nema slika.</translation>
    </message>
    <message>
        <source>Reading %1...</source>
        <translation>Čitanje %1...</translation>
    </message>
    <message>
        <source>Image %1 of %2: %3
%4 boxes, %5 ignored</source>
        <translation>Slika %1 od %2: %3
okvira: %4, zanemarenih: %5</translation>
    </message>
    <message>
        <source>
%1 proposals: Enter accepts, Backspace rejects</source>
        <translation>
prijedloga: %1; Enter prihvaća, Backspace odbacuje</translation>
    </message>
    <message>
        <source>
Selected: %1x%2 at (%3, %4)</source>
        <translation>
Odabran: %1x%2 na (%3, %4)</translation>
    </message>
    <message>
        <source>No frame after this one where annotation and detection disagree</source>
        <translation>Nakon ove nema slike na kojoj se oznaka i detekcija ne slažu</translation>
    </message>
    <message>
        <source>No next frame to copy the boxes to</source>
        <translation>Nema sljedeće slike na koju bi se kopirali okviri</translation>
    </message>
    <message>
        <source>This frame has no boxes to copy</source>
        <translation>Ova slika nema okvira za kopiranje</translation>
    </message>
    <message>
        <source>Copy boxes to next frame</source>
        <translation>Kopiranje okvira na sljedeću sliku</translation>
    </message>
    <message>
        <source>Select the box to track first</source>
        <translation>Najprije odaberite okvir za praćenje</translation>
    </message>
    <message>
        <source>No following frames to track the box through</source>
        <translation>Nema sljedećih slika kroz koje bi se pratio okvir</translation>
    </message>
    <message>
        <source>Tracking the box through %1 frames (%2)...</source>
        <translation>Praćenje okvira kroz %1 slika (%2)...</translation>
    </message>
    <message>
        <source>%1 proposed %2 boxes in %3 frames</source>
        <translation>%1 je predložio %2 okvira u %3 slika</translation>
    </message>
    <message>
        <source>No cascades loaded to detect with</source>
        <translation>Nema učitanih kaskada za detekciju</translation>
    </message>
    <message>
        <source>No following frames to detect in</source>
        <translation>Nema sljedećih slika za detekciju</translation>
    </message>
    <message>
        <source>Detecting in %1 frames...</source>
        <translation>Detekcija u %1 slika...</translation>
    </message>
    <message>
        <source>Detection failed: %1</source>
        <translation>Detekcija nije uspjela: %1</translation>
    </message>
    <message>
        <source>detector</source>
        <translation>detektor</translation>
    </message>
    <message>
        <source>Detecting...</source>
        <translation>Detekcija...</translation>
    </message>
    <message>
        <source>%1: cannot be read as an image</source>
        <translation>%1: nije moguće pročitati kao sliku</translation>
    </message>
    <message>
        <source>The detector&apos;s window: %1x%2 at (%3, %4)</source>
        <translation>Prozor detektora: %1x%2 na (%3, %4)</translation>
    </message>
    <message>
        <source>The detector found nothing here</source>
        <translation>Detektor ovdje nije ništa pronašao</translation>
    </message>
    <message>
        <source>Accept proposal</source>
        <translation>Prihvaćanje prijedloga</translation>
    </message>
    <message>
        <source>No proposals left</source>
        <translation>Nema više prijedloga</translation>
    </message>
    <message>
        <source>imglab datasets (*.xml);;All files (*)</source>
        <translation>Skupovi podataka imglab (*.xml);;Sve datoteke (*)</translation>
    </message>
    <message>
        <source>Image Folder</source>
        <translation>Mapa slika</translation>
    </message>
    <message>
        <source>imglab datasets (*.xml)</source>
        <translation>Skupovi podataka imglab (*.xml)</translation>
    </message>
    <message>
        <source>Video File</source>
        <translation>Video datoteka</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov *.mjpeg *.webm);;All files (*)</source>
        <translation>Video zapisi (*.avi *.mp4 *.mkv *.mov *.mjpeg *.webm);;Sve datoteke (*)</translation>
    </message>
    <message>
        <source>Folder for the Frames and the Dataset</source>
        <translation>Mapa za slike i skup podataka</translation>
    </message>
    <message>
        <source>Writing the frames of %1...</source>
        <translation>Zapisivanje slika iz %1...</translation>
    </message>
    <message>
        <source>New Dataset from Video</source>
        <translation>Novi skup podataka iz videa</translation>
    </message>
    <message>
        <source>Still busy with the last propagation or detection</source>
        <translation>Još traje prethodno prenošenje ili detekcija</translation>
    </message>
    <message>
        <source>No evaluation to say where annotation and detection disagree (Annotate &gt; Evaluate This Dataset)</source>
        <translation>Nema evaluacije koja bi pokazala gdje se anotacija i detekcija ne slažu (Označavanje &gt; Evaluiraj ovaj skup podataka)</translation>
    </message>
    <message>
        <source>Tracking</source>
        <translation>Praćenje</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>Detekcija</translation>
    </message>
    <message>
        <source>Reading the images of %1...</source>
        <translation>Čitanje slika iz %1...</translation>
    </message>
    <message>
        <source>Reading the images of %1</source>
        <translation>Čitanje slika iz %1</translation>
    </message>
    <message>
        <source>%1 holds a dataset already. Replace it and its frames?</source>
        <translation>%1 već sadrži skup podataka. Zamijeniti ga i njegove slike?</translation>
    </message>
    <message>
        <source>Reading the video %1</source>
        <translation>Čitanje videa %1</translation>
    </message>
</context>
<context>
    <name>tandem::AnnotationView</name>
    <message>
        <source>Delete box</source>
        <translation>Brisanje okvira</translation>
    </message>
    <message>
        <source>Ignore box</source>
        <translation>Zanemarivanje okvira</translation>
    </message>
    <message>
        <source>Stop ignoring box</source>
        <translation>Prestanak zanemarivanja okvira</translation>
    </message>
    <message>
        <source>Label box</source>
        <translation>Označavanje okvira</translation>
    </message>
    <message>
        <source>Draw box</source>
        <translation>Crtanje okvira</translation>
    </message>
    <message>
        <source>Move box</source>
        <translation>Pomicanje okvira</translation>
    </message>
    <message>
        <source>Resize box</source>
        <translation>Promjena veličine okvira</translation>
    </message>
    <message>
        <source>Open a dataset to annotate its frames.</source>
        <translation>Otvorite skup podataka za označavanje njegovih slika.</translation>
    </message>
    <message>
        <source>ignore</source>
        <translation>zanemari</translation>
    </message>
    <message>
        <source>%1 (ignore)</source>
        <translation>%1 (zanemari)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 - Enter accepts, Backspace rejects</source>
        <translation>%1 - Enter prihvaća, Backspace odbacuje</translation>
    </message>
</context>
<context>
    <name>tandem::CaptureStateLabel</name>
    <message>
        <source>camera stalled %1 s</source>
        <translation>kamera stoji %1 s</translation>
    </message>
</context>
<context>
    <name>tandem::CascadesPanel</name>
    <message>
        <source>Draw the windows of one cascade or of all</source>
        <translation>Crtaj prozore jedne kaskade ili svih</translation>
    </message>
    <message>
        <source>Cascade</source>
        <translation>Kaskada</translation>
    </message>
    <message>
        <source>Raw hits</source>
        <translation>Sirovi pogoci</translation>
    </message>
    <message>
        <source>Neighbours</source>
        <translation>Susjedi</translation>
    </message>
    <message>
        <source>Representative</source>
        <translation>Predstavnik</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Prikaži:</translation>
    </message>
    <message>
        <source>All cascades</source>
        <translation>Sve kaskade</translation>
    </message>
    <message>
        <source>%1x%2 at (%3, %4)</source>
        <translation>%1x%2 na (%3, %4)</translation>
    </message>
    <message>
        <source>%1, score %2</source>
        <translation>%1, rezultat %2</translation>
    </message>
</context>
<context>
    <name>tandem::ConnectDialog</name>
    <message>
        <source>Connect to Wifibot</source>
        <translation>Spajanje na Wifibot</translation>
    </message>
    <message>
        <source>A Wifibot on its network, or &lt;tt&gt;tandem-cli sim-serve&lt;/tt&gt; (127.0.0.1, port 15020).</source>
        <translation>Wifibot na svojoj mreži ili &lt;tt&gt;tandem-cli sim-serve&lt;/tt&gt; (127.0.0.1, port 15020).</translation>
    </message>
    <message>
        <source>host name or IP address</source>
        <translation>ime računala ili IP adresa</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>Računalo</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Spoji</translation>
    </message>
</context>
<context>
    <name>tandem::DetectionView</name>
    <message>
        <source>Open an image to run the cascades on it.</source>
        <translation>Otvorite sliku da biste na njoj pokrenuli kaskade.</translation>
    </message>
    <message>
        <source>&amp;Search Region</source>
        <translation>Područje &amp;pretrage</translation>
    </message>
    <message>
        <source>The part of the frame searched around the last hit (tracking)</source>
        <translation>Dio slike koji se pretražuje oko zadnjeg pogotka (praćenje)</translation>
    </message>
    <message>
        <source>Decided &amp;Class and Yaw</source>
        <translation>Odlučena &amp;klasa i zakret</translation>
    </message>
    <message>
        <source>The decided view class and the estimated yaw at the decided window</source>
        <translation>Odlučena klasa pogleda i procijenjeni zakret kod odlučenog prozora</translation>
    </message>
    <message>
        <source>Battery &amp;Colours</source>
        <translation>&amp;Boje baterija</translation>
    </message>
    <message>
        <source>The red and green battery pixels found in the decided window</source>
        <translation>Crveni i zeleni pikseli baterija pronađeni u odlučenom prozoru</translation>
    </message>
    <message>
        <source>&amp;Ground Truth</source>
        <translation>&amp;Stvarno stanje</translation>
    </message>
    <message>
        <source>The leader&apos;s true box in the simulated world</source>
        <translation>Stvarni okvir vođe u simuliranom svijetu</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>&amp;Povećaj</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>&amp;Smanji</translation>
    </message>
    <message>
        <source>&amp;Fit to Window</source>
        <translation>&amp;Prilagodi prozoru</translation>
    </message>
    <message>
        <source>x %1, y %2: RGB %3, %4, %5</source>
        <translation>x %1, y %2: RGB %3, %4, %5</translation>
    </message>
    <message>
        <source> | representative %1x%2</source>
        <translation> | reprezentativni %1x%2</translation>
    </message>
    <message>
        <source> | raw hit %1x%2</source>
        <translation> | sirovi pogodak %1x%2</translation>
    </message>
    <message>
        <source>%1, yaw %2°</source>
        <translation>%1, zakret %2°</translation>
    </message>
    <message>
        <source>%1, yaw unknown</source>
        <translation>%1, zakret nepoznat</translation>
    </message>
    <message>
        <source>#%1 %2 cm, yaw %3°</source>
        <translation>#%1 %2 cm, zakret %3°</translation>
    </message>
    <message>
        <source>#%1 %2 cm, yaw unknown</source>
        <translation>#%1 %2 cm, zakret nepoznat</translation>
    </message>
</context>
<context>
    <name>tandem::EstimatePlot</name>
    <message>
        <source>raw</source>
        <translation>izmjereno</translation>
    </message>
    <message>
        <source>median + MaxChange</source>
        <translation>medijan + MaxChange</translation>
    </message>
    <message>
        <source>EKF</source>
        <translation>EKF</translation>
    </message>
    <message>
        <source>true</source>
        <translation>stvarno</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Vrijednost</translation>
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
        <translation>RMSE prema stvarnom stanju (zadnjih %1 s): stvarno stanje nepoznato</translation>
    </message>
    <message>
        <source>RMSE at the detections (last %1 s): raw %2, median %3, EKF %4</source>
        <translation>RMSE pri detekcijama (zadnjih %1 s): izmjereno %2, medijan %3, EKF %4</translation>
    </message>
</context>
<context>
    <name>tandem::EvaluationPanel</name>
    <message>
        <source>Evaluate a dataset (File &gt; Evaluate Dataset...) to measure the cascades against its boxes.</source>
        <translation>Vrednujte skup podataka (Datoteka &gt; Vrednuj skup podataka...) da biste izmjerili kaskade prema njegovim okvirima.</translation>
    </message>
    <message>
        <source>Run Again</source>
        <translation>Pokreni ponovno</translation>
    </message>
    <message>
        <source>Detect again with the window&apos;s current cascades and search settings</source>
        <translation>Detektiraj ponovno s trenutačnim kaskadama i postavkama pretrage prozora</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Odustani</translation>
    </message>
    <message>
        <source>Track across images</source>
        <translation>Prati kroz slike</translation>
    </message>
    <message>
        <source>Search around the last hit as in a video (the next run); off, every image is searched whole and a threshold change is re-decided exactly</source>
        <translation>Pretraži oko zadnjeg pogotka kao u videu (sljedeće pokretanje); isključeno, svaka se slika pretražuje cijela i promjena praga ponovno se točno odlučuje</translation>
    </message>
    <message>
        <source>Next Error</source>
        <translation>Sljedeća pogreška</translation>
    </message>
    <message>
        <source>Cascade</source>
        <translation>Kaskada</translation>
    </message>
    <message>
        <source>TP</source>
        <translation>TP</translation>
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
        <translation>TN</translation>
    </message>
    <message>
        <source>Precision</source>
        <translation>Preciznost</translation>
    </message>
    <message>
        <source>Recall</source>
        <translation>Odziv</translation>
    </message>
    <message>
        <source>F</source>
        <translation>F</translation>
    </message>
    <message>
        <source>Each cascade on its own: its representative window when its neighbours exceed min_neighbours</source>
        <translation>Svaka kaskada zasebno: njezin predstavnički prozor kad njezini susjedi premašuju min_neighbours</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Slika</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Pogreška</translation>
    </message>
    <message>
        <source>Boxes</source>
        <translation>Okviri</translation>
    </message>
    <message>
        <source>The frames in error at the current thresholds; click one to open it</source>
        <translation>Slike s pogreškom pri trenutačnim pragovima; kliknite jednu da biste je otvorili</translation>
    </message>
    <message>
        <source>Frames in error:</source>
        <translation>Slike s pogreškom:</translation>
    </message>
    <message>
        <source>Load cascades first (File &gt; Open Cascade Folder...), then evaluate %1.</source>
        <translation>Najprije učitajte kaskade (Datoteka &gt; Otvori mapu kaskada...), zatim vrednujte %1.</translation>
    </message>
    <message>
        <source>Evaluating %1...</source>
        <translation>Vrednujem %1...</translation>
    </message>
    <message>
        <source>Evaluation of %1 cancelled.</source>
        <translation>Vrednovanje %1 otkazano.</translation>
    </message>
    <message>
        <source>Evaluation of %1 failed: %2</source>
        <translation>Vrednovanje %1 nije uspjelo: %2</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n image(s), %2 ms per frame</source>
        <translation>
            <numerusform>%1: %n slika, %2 ms po slici</numerusform>
            <numerusform>%1: %n slike, %2 ms po slici</numerusform>
            <numerusform>%1: %n slika, %2 ms po slici</numerusform>
        </translation>
    </message>
    <message>
        <source>Tracking was on: a threshold change is re-decided from this run&apos;s votes, which the search gathered around the first thresholds&apos; hits. Run again for exact figures.</source>
        <translation>Praćenje je bilo uključeno: promjena praga ponovno se odlučuje iz glasova ovog pokretanja, koje je pretraga skupila oko pogodaka prvih pragova. Pokrenite ponovno za točne brojke.</translation>
    </message>
    <message>
        <source>TP %1, FP %2, FN %3, TN %4: precision %5, recall %6, F %7 (min_neighbours %8, min_percentage %9 %)</source>
        <translation>TP %1, FP %2, FN %3, TN %4: preciznost %5, odziv %6, F %7 (min_neighbours %8, min_percentage %9 %)</translation>
    </message>
    <message>
        <source>miss and false alarm</source>
        <translation>promašaj i lažni alarm</translation>
    </message>
    <message>
        <source>miss</source>
        <translation>promašaj</translation>
    </message>
    <message>
        <source>false alarm</source>
        <translation>lažni alarm</translation>
    </message>
    <message>
        <source>%1 (+%2 ignored)</source>
        <translation>%1 (+%2 zanemareno)</translation>
    </message>
    <message>
        <source>The PR curve</source>
        <translation>PR krivulja</translation>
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
        <translation>Udaljenost koju pratitelj drži</translation>
    </message>
    <message>
        <source> /s</source>
        <translation> /s</translation>
    </message>
    <message>
        <source>Forward speed per cm of distance error (cm/s per cm)</source>
        <translation>Brzina naprijed po cm pogreške udaljenosti (cm/s po cm)</translation>
    </message>
    <message>
        <source>Turn rate per radian of bearing</source>
        <translation>Brzina okretanja po radijanu smjera</translation>
    </message>
    <message>
        <source>Raw</source>
        <translation>Izmjereno</translation>
    </message>
    <message>
        <source>Median + MaxChange</source>
        <translation>Medijan + MaxChange</translation>
    </message>
    <message>
        <source>EKF</source>
        <translation>EKF</translation>
    </message>
    <message>
        <source>The measurement the controller acts on</source>
        <translation>Mjerenje prema kojem regulator upravlja</translation>
    </message>
    <message>
        <source>Off: the follower only estimates and stands still</source>
        <translation>Isključeno: pratitelj samo procjenjuje i stoji</translation>
    </message>
    <message>
        <source>Set point</source>
        <translation>Zadana udaljenost</translation>
    </message>
    <message>
        <source>Distance gain</source>
        <translation>Pojačanje udaljenosti</translation>
    </message>
    <message>
        <source>Bearing gain</source>
        <translation>Pojačanje smjera</translation>
    </message>
    <message>
        <source>Filter</source>
        <translation>Filtar</translation>
    </message>
    <message>
        <source>Following: click to stop</source>
        <translation>Praćenje: kliknite za zaustavljanje</translation>
    </message>
    <message>
        <source>Stopped: click to follow</source>
        <translation>Zaustavljeno: kliknite za praćenje</translation>
    </message>
    <message>
        <source>Distance error %1 cm, offset %2 cm
Command left %3, right %4 cm/s</source>
        <translation>Pogreška udaljenosti %1 cm, pomak %2 cm
Naredba lijevo %3, desno %4 cm/s</translation>
    </message>
    <message>
        <source>No leader in sight: standing still</source>
        <translation>Vođa nije na vidiku: stoji</translation>
    </message>
    <message>
        <source>Not running</source>
        <translation>Ne radi</translation>
    </message>
    <message>
        <source>Leader&apos;s heading (side views)</source>
        <translation>Smjer vođe (bočni pogledi)</translation>
    </message>
    <message>
        <source>The offset EKF also takes the leader&apos;s sideways speed from the yaw of side views and its estimated speed; off: the paper&apos;s filter</source>
        <translation>EKF pomaka uzima i bočnu brzinu vođe iz zakreta bočnih pogleda i njegove procijenjene brzine; isključeno: filtar iz članka</translation>
    </message>
    <message>
        <source>Leader speed %1 cm/s</source>
        <translation>Brzina vođe %1 cm/s</translation>
    </message>
</context>
<context>
    <name>tandem::FrameCache</name>
    <message>
        <source>%1: cannot be read (%2)</source>
        <translation>%1: nije moguće pročitati (%2)</translation>
    </message>
</context>
<context>
    <name>tandem::ImageTablePanel</name>
    <message>
        <source>Neighbours of each cascade on each image; click an image to show it</source>
        <translation>Susjedi svake kaskade na svakoj slici; kliknite sliku da je prikažete</translation>
    </message>
    <message>
        <source>Export Table as CSV...</source>
        <translation>Izvezi tablicu kao CSV...</translation>
    </message>
    <message numerus="yes">
        <source>Detecting on %n image(s)...</source>
        <translation>
            <numerusform>Detekcija na %n slici...</numerusform>
            <numerusform>Detekcija na %n slike...</numerusform>
            <numerusform>Detekcija na %n slika...</numerusform>
        </translation>
    </message>
    <message>
        <source>Detecting: %1 of %2 images done...</source>
        <translation>Detekcija: gotovo %1 od %2 slika...</translation>
    </message>
    <message>
        <source>No table: %1</source>
        <translation>Nema tablice: %1</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Slika</translation>
    </message>
    <message>
        <source>Selected</source>
        <translation>Odabrana</translation>
    </message>
    <message>
        <source>Hit</source>
        <translation>Pogodak</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Klasa</translation>
    </message>
    <message>
        <source>cannot be read</source>
        <translation>nije čitljiva</translation>
    </message>
    <message>
        <source>%1: %2 neighbours, %3 raw hits</source>
        <translation>%1: %2 susjeda, %3 sirovih pogodaka</translation>
    </message>
    <message>
        <source>-</source>
        <translation>-</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>da</translation>
    </message>
    <message>
        <source>no</source>
        <translation>ne</translation>
    </message>
    <message>
        <source>%1 images, %2 with a hit; the selected cascade in bold, green when it was a hit.</source>
        <translation>%1 slika, %2 s pogotkom; odabrana kaskada podebljano, zeleno kad je pogodila.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; cannot be written: %2</source>
        <translation>„%1” nije moguće zapisati: %2</translation>
    </message>
    <message>
        <source>Export Table as CSV</source>
        <translation>Izvezi tablicu kao CSV</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV datoteke (*.csv)</translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation>Izvezeno u %1</translation>
    </message>
    <message>
        <source>Open several images (File &gt; Open Images into Table...) to compare the cascades on them.</source>
        <translation>Otvorite nekoliko slika (Datoteka &gt; Otvori slike u tablicu...) da na njima usporedite kaskade.</translation>
    </message>
    <message>
        <source>The image table</source>
        <translation>Tablica slika</translation>
    </message>
</context>
<context>
    <name>tandem::LiveRun</name>
    <message>
        <source>%1: a recording is running already</source>
        <translation>%1: snimanje je već u tijeku</translation>
    </message>
    <message>
        <source>%1: the run has ended, nothing to record</source>
        <translation>%1: rad je završio, nema se što snimiti</translation>
    </message>
</context>
<context>
    <name>tandem::LiveSession</name>
    <message>
        <source>%1 ended</source>
        <translation>%1 je završeno</translation>
    </message>
    <message>
        <source>%1 stopped: %2</source>
        <translation>%1 je zaustavljeno: %2</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Uživo</translation>
    </message>
    <message>
        <source>%1 stopped:
%2</source>
        <translation>%1 je zaustavljeno:
%2</translation>
    </message>
    <message>
        <source>t %1 s | distance true %2, raw %3, EKF %4 cm | offset true %5, EKF %6 cm | yaw true %7°, seen %8° | %9 fps, detection %10 ms, %11 dropped%12</source>
        <translation>t %1 s | udaljenost stvarna %2, izmjerena %3, EKF %4 cm | pomak stvarni %5, EKF %6 cm | zakret stvarni %7°, viđen %8° | %9 sl/s, detekcija %10 ms, %11 odbačeno%12</translation>
    </message>
    <message>
        <source> | recording</source>
        <translation> | snimanje</translation>
    </message>
</context>
<context>
    <name>tandem::LiveSimulation</name>
    <message>
        <source>Simulated world (%1)</source>
        <translation>Simulirani svijet (%1)</translation>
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
        <translation>Susjedi</translation>
    </message>
    <message>
        <source>Cascades</source>
        <translation>Kaskade</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datoteka</translation>
    </message>
    <message>
        <source>&amp;Open Image...</source>
        <translation>&amp;Otvori sliku...</translation>
    </message>
    <message>
        <source>Open Cascade &amp;Folder...</source>
        <translation>Otvori &amp;mapu kaskada...</translation>
    </message>
    <message>
        <source>Open Cascade &amp;Files...</source>
        <translation>Otvori &amp;datoteke kaskada...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Izlaz</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Prikaz</translation>
    </message>
    <message>
        <source>&amp;Raw Hits</source>
        <translation>&amp;Sirovi pogoci</translation>
    </message>
    <message>
        <source>Re&amp;presentative Windows</source>
        <translation>&amp;Predstavnički prozori</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>P&amp;omoć</translation>
    </message>
    <message>
        <source>&amp;About Tandem</source>
        <translation>&amp;O Tandemu</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Glavna</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Spremno</translation>
    </message>
    <message>
        <source>Some cascades could not be loaded:
%1</source>
        <translation>Neke kaskade nije bilo moguće učitati:
%1</translation>
    </message>
    <message>
        <source>Open Image</source>
        <translation>Otvori sliku</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an image Tandem can read.</source>
        <translation>&apos;%1&apos; nije slika koju Tandem može pročitati.</translation>
    </message>
    <message>
        <source>%1 - Tandem</source>
        <translation>%1 - Tandem</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.pgm *.ppm *.webp)</source>
        <translation>Slike (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.pgm *.ppm *.webp)</translation>
    </message>
    <message>
        <source>Open Cascade Folder</source>
        <translation>Otvori mapu kaskada</translation>
    </message>
    <message>
        <source>Open Cascade Files</source>
        <translation>Otvori datoteke kaskada</translation>
    </message>
    <message>
        <source>OpenCV cascades (*.xml)</source>
        <translation>OpenCV kaskade (*.xml)</translation>
    </message>
    <message>
        <source>%1 cascades, detection %2 ms</source>
        <translation>Kaskada: %1, detekcija %2 ms</translation>
    </message>
    <message>
        <source>About Tandem</source>
        <translation>O Tandemu</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Tandem %1&lt;/h3&gt;&lt;p&gt;A workbench for visual leader-follower tracking of mobile robots: five Haar cascades, distance and offset, extended Kalman filters and following.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Tandem %1&lt;/h3&gt;&lt;p&gt;Radno okruženje za vizualno praćenje vođe i sljedbenika među mobilnim robotima: pet Haarovih kaskada, udaljenost i pomak, prošireni Kalmanovi filtri i slijeđenje.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Simulated world - Tandem</source>
        <translation>Simulirani svijet - Tandem</translation>
    </message>
    <message>
        <source>Starting the simulated world...</source>
        <translation>Pokretanje simuliranog svijeta...</translation>
    </message>
    <message>
        <source>&amp;Simulated World</source>
        <translation>&amp;Simulirani svijet</translation>
    </message>
    <message>
        <source>The leader circling, the follower following it, live</source>
        <translation>Vođa kruži, pratitelj ga slijedi, uživo</translation>
    </message>
    <message>
        <source>Thresholds</source>
        <translation>Pragovi</translation>
    </message>
    <message>
        <source>&amp;Pause Plots</source>
        <translation>&amp;Zaustavi grafove</translation>
    </message>
    <message>
        <source>Open Source</source>
        <translation>Otvori izvor</translation>
    </message>
    <message>
        <source>Load cascades first.</source>
        <translation>Najprije učitajte kaskade.</translation>
    </message>
    <message>
        <source>Opening %1...</source>
        <translation>Otvaram %1...</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Praćenje</translation>
    </message>
    <message>
        <source>Recordings &amp;Folder...</source>
        <translation>&amp;Mapa snimaka...</translation>
    </message>
    <message>
        <source>Recordings Folder</source>
        <translation>Mapa snimaka</translation>
    </message>
    <message>
        <source>&amp;Sources</source>
        <translation>&amp;Izvori</translation>
    </message>
    <message>
        <source>Se&amp;ttings</source>
        <translation>&amp;Postavke</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Jezik</translation>
    </message>
    <message>
        <source>Image &amp;Folder...</source>
        <translation>&amp;Mapa slika...</translation>
    </message>
    <message>
        <source>The images of a folder, in name order, a few a second</source>
        <translation>Slike iz mape, po redu imena, nekoliko u sekundi</translation>
    </message>
    <message>
        <source>&amp;Video File...</source>
        <translation>&amp;Video datoteka...</translation>
    </message>
    <message>
        <source>A video file, at its own pace</source>
        <translation>Video datoteka, vlastitim tempom</translation>
    </message>
    <message>
        <source>&amp;Camera...</source>
        <translation>&amp;Kamera...</translation>
    </message>
    <message>
        <source>A camera device (Video4Linux)</source>
        <translation>Uređaj kamere (Video4Linux)</translation>
    </message>
    <message>
        <source>&amp;MJPEG Stream...</source>
        <translation>&amp;MJPEG tok...</translation>
    </message>
    <message>
        <source>An MJPEG stream over HTTP, e.g. a Wifibot&apos;s camera</source>
        <translation>MJPEG tok preko HTTP-a, npr. kamera Wifibota</translation>
    </message>
    <message>
        <source>&amp;Replay Recording...</source>
        <translation>&amp;Reproduciraj snimku...</translation>
    </message>
    <message>
        <source>A session folder recorded with Record or tandem-cli follow --record</source>
        <translation>Mapa sesije snimljena sa Snimaj ili tandem-cli follow --record</translation>
    </message>
    <message>
        <source>S&amp;top</source>
        <translation>&amp;Zaustavi</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Zaustavljeno</translation>
    </message>
    <message>
        <source>Replay Recording</source>
        <translation>Reproduciraj snimku</translation>
    </message>
    <message>
        <source>Image Folder</source>
        <translation>Mapa slika</translation>
    </message>
    <message>
        <source>&apos;%1&apos; holds no recording (no telemetry.csv).</source>
        <translation>„%1” ne sadrži snimku (nema telemetry.csv).</translation>
    </message>
    <message>
        <source>Video File</source>
        <translation>Video datoteka</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov *.mjpeg *.webm);;All files (*)</source>
        <translation>Video zapisi (*.avi *.mp4 *.mkv *.mov *.mjpeg *.webm);;Sve datoteke (*)</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>Camera device number (/dev/videoN):</source>
        <translation>Broj uređaja kamere (/dev/videoN):</translation>
    </message>
    <message>
        <source>MJPEG Stream</source>
        <translation>MJPEG tok</translation>
    </message>
    <message>
        <source>Stream URL (a Wifibot&apos;s camera: http://ROBOT:8080/?action=stream):</source>
        <translation>URL toka (kamera Wifibota: http://ROBOT:8080/?action=stream):</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Jezik</translation>
    </message>
    <message>
        <source>Tandem will speak %1 from its next start.</source>
        <translation>Tandem će govoriti %1 od sljedećeg pokretanja.</translation>
    </message>
    <message>
        <source>The image pixel under the mouse, its colour and the window there</source>
        <translation>Piksel slike ispod miša, njegova boja i prozor na tom mjestu</translation>
    </message>
    <message>
        <source>Estimates</source>
        <translation>Procjene</translation>
    </message>
    <message>
        <source>Image Table</source>
        <translation>Tablica slika</translation>
    </message>
    <message>
        <source>Open &amp;Images into Table...</source>
        <translation>Otvori &amp;slike u tablicu...</translation>
    </message>
    <message>
        <source>Several images into the Image Table: every cascade on each</source>
        <translation>Nekoliko slika u tablicu slika: svaka kaskada na svakoj</translation>
    </message>
    <message>
        <source>Open Image F&amp;older into Table...</source>
        <translation>Otvori m&amp;apu slika u tablicu...</translation>
    </message>
    <message>
        <source>&amp;Export Table as CSV...</source>
        <translation>&amp;Izvezi tablicu kao CSV...</translation>
    </message>
    <message>
        <source>Distance</source>
        <translation>Udaljenost</translation>
    </message>
    <message>
        <source>cm</source>
        <translation>cm</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Pomak</translation>
    </message>
    <message>
        <source>Open Images</source>
        <translation>Otvori slike</translation>
    </message>
    <message>
        <source>Open the cascades first.</source>
        <translation>Najprije otvorite kaskade.</translation>
    </message>
    <message>
        <source>Open Image Folder</source>
        <translation>Otvori mapu slika</translation>
    </message>
    <message>
        <source>Annotation - Tandem</source>
        <translation>Označavanje - Tandem</translation>
    </message>
    <message>
        <source>%1[*] - Tandem</source>
        <translation>%1[*] - Tandem</translation>
    </message>
    <message>
        <source>Open Dataset</source>
        <translation>Otvori skup podataka</translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation>Vrednovanje</translation>
    </message>
    <message>
        <source>Evaluate &amp;Dataset...</source>
        <translation>Vrednuj &amp;skup podataka...</translation>
    </message>
    <message>
        <source>Evaluate Dataset</source>
        <translation>Vrednuj skup podataka</translation>
    </message>
    <message>
        <source>imglab datasets (*.xml);;All files (*)</source>
        <translation>imglab skupovi podataka (*.xml);;Sve datoteke (*)</translation>
    </message>
    <message>
        <source>&amp;Evaluate This Dataset</source>
        <translation>&amp;Evaluiraj ovaj skup podataka</translation>
    </message>
    <message>
        <source>Evaluate: no dataset is open</source>
        <translation>Evaluacija: nijedan skup podataka nije otvoren</translation>
    </message>
    <message>
        <source>%1 loaded into the bank</source>
        <translation>%1 učitana u skup kaskada</translation>
    </message>
    <message>
        <source>Train Cascade</source>
        <translation>Treniranje kaskade</translation>
    </message>
    <message>
        <source>T&amp;ools</source>
        <translation>&amp;Alati</translation>
    </message>
    <message>
        <source>&amp;Train Cascade...</source>
        <translation>&amp;Treniraj kaskadu...</translation>
    </message>
    <message>
        <source>Open Detector &amp;Model...</source>
        <translation>Otvori &amp;model detektora...</translation>
    </message>
    <message>
        <source>A SIFT + Bag-of-Words + SVM model (tandem-cli train-bow) instead of the cascades</source>
        <translation>Model SIFT + Bag-of-Words + SVM (tandem-cli train-bow) umjesto kaskada</translation>
    </message>
    <message>
        <source>Open Detector Model</source>
        <translation>Otvori model detektora</translation>
    </message>
    <message>
        <source>%1 is not a detector model Tandem can use:
%2</source>
        <translation>%1 nije model detektora koji Tandem može koristiti:
%2</translation>
    </message>
    <message>
        <source>%1: not loaded</source>
        <translation>%1: nije učitan</translation>
    </message>
    <message>
        <source>Detecting with the BoW model %1</source>
        <translation>Detekcija BoW modelom %1</translation>
    </message>
    <message>
        <source>BoW model %1
SHA-256 %2
%3 visual words, window %4x%5, SVM threshold %6</source>
        <translation>BoW model %1
SHA-256 %2
%3 vizualnih riječi, prozor %4x%5, SVM prag %6</translation>
    </message>
    <message>
        <source>BoW models (*.yml *.yaml);;All files (*)</source>
        <translation>BoW modeli (*.yml *.yaml);;Sve datoteke (*)</translation>
    </message>
    <message>
        <source>BoW model, detection %1 ms</source>
        <translation>BoW model, detekcija %1 ms</translation>
    </message>
</context>
<context>
    <name>tandem::NeighbourPlot</name>
    <message>
        <source>Neighbours</source>
        <translation>Susjedi</translation>
    </message>
    <message>
        <source>min_neighbours</source>
        <translation>min. susjeda</translation>
    </message>
    <message>
        <source>hit</source>
        <translation>pogodak</translation>
    </message>
</context>
<context>
    <name>tandem::PrCurvePlot</name>
    <message>
        <source>Recall</source>
        <translation>Odziv</translation>
    </message>
    <message>
        <source>Precision</source>
        <translation>Preciznost</translation>
    </message>
    <message>
        <source>min_neighbours sweep</source>
        <translation>raspon min_neighbours</translation>
    </message>
    <message>
        <source>current thresholds</source>
        <translation>trenutačni pragovi</translation>
    </message>
</context>
<context>
    <name>tandem::RecordingControl</name>
    <message>
        <source>&amp;Record</source>
        <translation>&amp;Snimaj</translation>
    </message>
    <message>
        <source>Record the live run as a session folder (frames, telemetry, settings) to replay</source>
        <translation>Snimi rad uživo u mapu sesije (slike, telemetrija, postavke) za ponovno reproduciranje</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>Snimanje</translation>
    </message>
    <message>
        <source>Cannot record:
%1</source>
        <translation>Snimanje nije moguće:
%1</translation>
    </message>
    <message>
        <source>%1: nothing runs live to record</source>
        <translation>%1: ništa se ne izvodi uživo za snimanje</translation>
    </message>
    <message>
        <source>The recording failed:
%1</source>
        <translation>Snimanje nije uspjelo:
%1</translation>
    </message>
    <message>
        <source>Recorded to %1</source>
        <translation>Snimljeno u %1</translation>
    </message>
</context>
<context>
    <name>tandem::RobotConnection</name>
    <message>
        <source>Teleoperation</source>
        <translation>Daljinsko upravljanje</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Robot</translation>
    </message>
    <message>
        <source>&amp;Connect to Wifibot...</source>
        <translation>&amp;Spoji se na Wifibot...</translation>
    </message>
    <message>
        <source>Connect to a Wifibot or to tandem-cli sim-serve over TCP</source>
        <translation>Spoji se na Wifibot ili na tandem-cli sim-serve preko TCP-a</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Odspoji</translation>
    </message>
    <message>
        <source>No robot</source>
        <translation>Nema robota</translation>
    </message>
    <message>
        <source>Robot &gt; Connect to Wifibot...</source>
        <translation>Robot &gt; Spoji se na Wifibot...</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>tandem::RobotFollowing</name>
    <message>
        <source>&amp;Follow with the Robot</source>
        <translation>&amp;Prati s robotom</translation>
    </message>
    <message>
        <source>The connected Wifibot follows the leader its camera (the live source) sees, with the Follow dock&apos;s settings</source>
        <translation>Spojeni Wifibot prati vođu kojeg vidi njegova kamera (izvor uživo), s postavkama ploče Praćenje</translation>
    </message>
    <message>
        <source>Follow with the robot: open its camera first (Sources &gt; MJPEG Stream...)</source>
        <translation>Praćenje s robotom: najprije otvorite njegovu kameru (Izvori &gt; MJPEG tok...)</translation>
    </message>
    <message>
        <source>Follow with the robot: connect to it first (Robot menu)</source>
        <translation>Praćenje s robotom: najprije se spojite na njega (izbornik Robot)</translation>
    </message>
    <message>
        <source>Following with %1</source>
        <translation>Praćenje s %1</translation>
    </message>
</context>
<context>
    <name>tandem::StillDetection</name>
    <message>
        <source>Detecting...</source>
        <translation>Detekcija...</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>Detekcija</translation>
    </message>
</context>
<context>
    <name>tandem::TeleopPanel</name>
    <message>
        <source>&amp;Teleoperation on</source>
        <translation>&amp;Daljinsko upravljanje uključeno</translation>
    </message>
    <message>
        <source>Off, keys do nothing; on, they drive the robot while the panel has the keyboard</source>
        <translation>Isključeno, tipke ne rade ništa; uključeno, upravljaju robotom dok ploča ima tipkovnicu</translation>
    </message>
    <message>
        <source>Forward speed</source>
        <translation>Brzina naprijed</translation>
    </message>
    <message>
        <source>Wheel speed forward and back, ticks per 50 ms (at most 360)</source>
        <translation>Brzina kotača naprijed i natrag, impulsi po 50 ms (najviše 360)</translation>
    </message>
    <message>
        <source>Turn speed</source>
        <translation>Brzina skretanja</translation>
    </message>
    <message>
        <source>How much faster the outer wheel turns than the middle, ticks per 50 ms</source>
        <translation>Koliko se vanjski kotač okreće brže od sredine, impulsi po 50 ms</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Veza</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Naredba</translation>
    </message>
    <message>
        <source>Wheel speeds</source>
        <translation>Brzine kotača</translation>
    </message>
    <message>
        <source>Odometry</source>
        <translation>Odometrija</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Baterija</translation>
    </message>
    <message>
        <source>IR</source>
        <translation>IR</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>zaustavljeno</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>Odspojeno</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>Spajanje</translation>
    </message>
    <message>
        <source>Connected</source>
        <translation>Spojeno</translation>
    </message>
    <message>
        <source>Lost</source>
        <translation>Izgubljeno</translation>
    </message>
    <message>
        <source>left %1, right %2</source>
        <translation>lijevo %1, desno %2</translation>
    </message>
    <message>
        <source>no robot</source>
        <translation>nema robota</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>left %1, right %2 ticks/50 ms</source>
        <translation>lijevo %1, desno %2 impulsa/50 ms</translation>
    </message>
    <message>
        <source>left %1, right %2 ticks</source>
        <translation>lijevo %1, desno %2 impulsa</translation>
    </message>
    <message>
        <source>%1 V</source>
        <translation>%1 V</translation>
    </message>
    <message>
        <source>front %1 / %2, rear %3 / %4 (left / right)</source>
        <translation>naprijed %1 / %2, straga %3 / %4 (lijevo / desno)</translation>
    </message>
    <message>
        <source>Teleoperation is off: keys do nothing.</source>
        <translation>Daljinsko upravljanje je isključeno: tipke ne rade ništa.</translation>
    </message>
    <message>
        <source>Click here to give the keyboard to the robot.</source>
        <translation>Kliknite ovdje da robotu date tipkovnicu.</translation>
    </message>
    <message>
        <source>Hold W/↑ S/↓ to drive, A/← D/→ to turn; release or Space stops.</source>
        <translation>Držite W/↑ S/↓ za vožnju, A/← D/→ za skretanje; otpuštanje ili razmaknica zaustavlja.</translation>
    </message>
</context>
<context>
    <name>tandem::ThresholdsPanel</name>
    <message>
        <source>Min neighbours</source>
        <translation>Min. susjeda</translation>
    </message>
    <message>
        <source>A cascade detects when its neighbours are more than this</source>
        <translation>Kaskada detektira kad ima više susjeda od ovoga</translation>
    </message>
    <message>
        <source>Min percentage</source>
        <translation>Min. postotak</translation>
    </message>
    <message>
        <source>Share of the recent frames in which the cascade must have been the candidate</source>
        <translation>Udio nedavnih slika u kojima je kaskada morala biti kandidat</translation>
    </message>
    <message>
        <source>How many recent frames the percentage looks at</source>
        <translation>Na koliko nedavnih slika se postotak odnosi</translation>
    </message>
    <message>
        <source>History (frames)</source>
        <translation>Povijest (slike)</translation>
    </message>
    <message>
        <source>Scale step</source>
        <translation>Korak skale</translation>
    </message>
    <message>
        <source>The image shrinks by this per scale step (the paper&apos;s 0.95; the scale factor is its inverse)</source>
        <translation>Slika se smanjuje ovoliko po koraku skale (u članku 0,95; faktor skale je njegova recipročna vrijednost)</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>cascade&apos;s window</source>
        <translation>prozor kaskade</translation>
    </message>
    <message>
        <source>Smallest window width searched</source>
        <translation>Najmanja pretraživana širina prozora</translation>
    </message>
    <message>
        <source>Min width</source>
        <translation>Min. širina</translation>
    </message>
    <message>
        <source>Tracking margin</source>
        <translation>Rub praćenja</translation>
    </message>
    <message>
        <source>Tracking searches the last window grown on each side by this many of its sizes</source>
        <translation>Praćenje pretražuje zadnji prozor proširen sa svake strane za ovoliko njegovih veličina</translation>
    </message>
    <message>
        <source>A window is a candidate when its SVM score exceeds this (the model&apos;s own threshold at first)</source>
        <translation>Prozor je kandidat kada mu SVM rezultat premaši ovu vrijednost (isprva prag samog modela)</translation>
    </message>
    <message>
        <source>SVM threshold</source>
        <translation>SVM prag</translation>
    </message>
    <message>
        <source>A BoW model searches at its own scales</source>
        <translation>BoW model pretražuje u vlastitim mjerilima</translation>
    </message>
    <message>
        <source>frames it detected in</source>
        <translation>slike u kojima je detektirala</translation>
    </message>
    <message>
        <source>frames it was selected in</source>
        <translation>slike u kojima je odabrana</translation>
    </message>
    <message>
        <source>Which of the recent frames count for the selected cascade&apos;s percentage: those in which it detected (more than min neighbours), or those in which it was selected</source>
        <translation>Koje se nedavne slike broje za postotak odabrane kaskade: one u kojima je detektirala (više susjeda od minimuma) ili one u kojima je bila odabrana</translation>
    </message>
    <message>
        <source>History counts</source>
        <translation>Povijest broji</translation>
    </message>
    <message>
        <source>Auto gain</source>
        <translation>Automatsko pojačanje</translation>
    </message>
    <message>
        <source>Brighten a dark frame: one gain takes its 99th-percentile grey level to white, at most 4x (finds more leaders in dim light)</source>
        <translation>Posvijetli tamnu sliku: jedno pojačanje dovodi njezin 99. percentil sive do bijele, najviše 4x (nalazi više vođa pri slabom svjetlu)</translation>
    </message>
    <message>
        <source>Equalise</source>
        <translation>Izjednači</translation>
    </message>
    <message>
        <source>Equalise the grey frame&apos;s histogram before the search</source>
        <translation>Izjednači histogram sive slike prije pretrage</translation>
    </message>
    <message>
        <source>Grey frame</source>
        <translation>Siva slika</translation>
    </message>
</context>
<context>
    <name>tandem::TimePlot</name>
    <message>
        <source>Time (s)</source>
        <translation>Vrijeme (s)</translation>
    </message>
</context>
<context>
    <name>tandem::TrainCascadePanel</name>
    <message>
        <source>an imglab dataset (.xml)</source>
        <translation>skup podataka imglab (.xml)</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Pregledaj...</translation>
    </message>
    <message>
        <source>Dataset</source>
        <translation>Skup podataka</translation>
    </message>
    <message>
        <source>Every box, any label</source>
        <translation>Svaki okvir, bilo koja oznaka</translation>
    </message>
    <message>
        <source>Boxes with these labels:</source>
        <translation>Okviri s ovim oznakama:</translation>
    </message>
    <message>
        <source>Wifibot %1 (its view classes)</source>
        <translation>Wifibot %1 (njegove klase pogleda)</translation>
    </message>
    <message>
        <source>person, robot_a</source>
        <translation>person, robot_a</translation>
    </message>
    <message>
        <source>Positives</source>
        <translation>Pozitivni uzorci</translation>
    </message>
    <message>
        <source>Window (px)</source>
        <translation>Prozor (px)</translation>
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
        <translation>stupnjevi</translation>
    </message>
    <message>
        <source>positives</source>
        <translation>pozitivni</translation>
    </message>
    <message>
        <source>negatives per stage</source>
        <translation>negativnih po stupnju</translation>
    </message>
    <message>
        <source>Training</source>
        <translation>Treniranje</translation>
    </message>
    <message>
        <source>the dataset&apos;s frames without boxes</source>
        <translation>slike skupa podataka bez okvira</translation>
    </message>
    <message>
        <source>Add Folder...</source>
        <translation>Dodaj mapu...</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Ukloni</translation>
    </message>
    <message>
        <source>Negatives</source>
        <translation>Negativni uzorci</translation>
    </message>
    <message>
        <source>Images of the dataset kept out of training, chosen before it starts, to measure the cascade on</source>
        <translation>Slike skupa podataka izostavljene iz treniranja, odabrane prije početka, na kojima se kaskada mjeri</translation>
    </message>
    <message>
        <source>Held out</source>
        <translation>Izostavljeno</translation>
    </message>
    <message>
        <source>the cascade to write (.xml)</source>
        <translation>kaskada koja se zapisuje (.xml)</translation>
    </message>
    <message>
        <source>Cascade</source>
        <translation>Kaskada</translation>
    </message>
    <message>
        <source>Train</source>
        <translation>Treniraj</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Odustani</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Nastavi</translation>
    </message>
    <message>
        <source>Continue from the checkpoint of the stages trained so far</source>
        <translation>Nastavi od kontrolne točke dosad treniranih stupnjeva</translation>
    </message>
    <message>
        <source>Load into Bank</source>
        <translation>Učitaj u skup kaskada</translation>
    </message>
    <message>
        <source>not started</source>
        <translation>nije pokrenuto</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Stupanj</translation>
    </message>
    <message>
        <source>Weak</source>
        <translation>Slabi</translation>
    </message>
    <message>
        <source>Hit rate</source>
        <translation>Stopa pogodaka</translation>
    </message>
    <message>
        <source>False alarm</source>
        <translation>Lažni alarm</translation>
    </message>
    <message>
        <source>Negatives accepted</source>
        <translation>Prihvaćeni negativni</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Vrijeme (s)</translation>
    </message>
    <message>
        <source>Name the dataset to train from.</source>
        <translation>Navedite skup podataka za treniranje.</translation>
    </message>
    <message>
        <source>Name the cascade file to write.</source>
        <translation>Navedite datoteku kaskade koja se zapisuje.</translation>
    </message>
    <message>
        <source>Name the labels of the boxes to train on.</source>
        <translation>Navedite oznake okvira za treniranje.</translation>
    </message>
    <message>
        <source>The window may cover at most 2500 pixels (50x50).</source>
        <translation>Prozor smije pokrivati najviše 2500 piksela (50x50).</translation>
    </message>
    <message>
        <source>reading the dataset...</source>
        <translation>čitanje skupa podataka...</translation>
    </message>
    <message>
        <source>Resuming %1 from its checkpoint</source>
        <translation>Nastavlja se %1 od kontrolne točke</translation>
    </message>
    <message>
        <source>Training %1 from %2</source>
        <translation>Treniranje %1 iz %2</translation>
    </message>
    <message>
        <source>%1 positive boxes, %2 samples, %3 background images</source>
        <translation>%1 pozitivnih okvira, %2 uzoraka, %3 slika pozadine</translation>
    </message>
    <message numerus="yes">
        <source>%n image(s) held out: %1</source>
        <translation>
            <numerusform>%n slika izostavljena: %1</numerusform>
            <numerusform>%n slike izostavljene: %1</numerusform>
            <numerusform>%n slika izostavljeno: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>stage 1...</source>
        <translation>stupanj 1...</translation>
    </message>
    <message>
        <source>cancelling...</source>
        <translation>prekidanje...</translation>
    </message>
    <message>
        <source>Cancelled: the stages finished so far stay in the checkpoint.</source>
        <translation>Prekinuto: dovršeni stupnjevi ostaju u kontrolnoj točki.</translation>
    </message>
    <message>
        <source>resumed</source>
        <translation>nastavljeno</translation>
    </message>
    <message>
        <source>, about %1 left</source>
        <translation>, još oko %1</translation>
    </message>
    <message>
        <source>%1 / %2 stages%3</source>
        <translation>%1 / %2 stupnjeva%3</translation>
    </message>
    <message>
        <source>Training cancelled: %1. Resume continues from the checkpoint.</source>
        <translation>Treniranje prekinuto: %1. Nastavi kreće od kontrolne točke.</translation>
    </message>
    <message>
        <source>Training failed: %1</source>
        <translation>Treniranje nije uspjelo: %1</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>prekinuto</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>nije uspjelo</translation>
    </message>
    <message numerus="yes">
        <source>done: %n stage(s) in %1</source>
        <translation>
            <numerusform>gotovo: %n stupanj za %1</numerusform>
            <numerusform>gotovo: %n stupnja za %1</numerusform>
            <numerusform>gotovo: %n stupnjeva za %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Wrote %1: %n stage(s).</source>
        <translation>
            <numerusform>Zapisano %1: %n stupanj.</numerusform>
            <numerusform>Zapisano %1: %n stupnja.</numerusform>
            <numerusform>Zapisano %1: %n stupnjeva.</numerusform>
        </translation>
    </message>
    <message>
        <source>The held-out evaluation failed: %1</source>
        <translation>Mjerenje na izostavljenim slikama nije uspjelo: %1</translation>
    </message>
    <message>
        <source>Train from Dataset</source>
        <translation>Treniranje iz skupa podataka</translation>
    </message>
    <message>
        <source>imglab datasets (*.xml)</source>
        <translation>Skupovi podataka imglab (*.xml)</translation>
    </message>
    <message>
        <source>Cascade to Write</source>
        <translation>Kaskada koja se zapisuje</translation>
    </message>
    <message>
        <source>OpenCV cascades (*.xml)</source>
        <translation>OpenCV kaskade (*.xml)</translation>
    </message>
    <message>
        <source>Negatives: Image Folder</source>
        <translation>Negativni uzorci: mapa slika</translation>
    </message>
    <message numerus="yes">
        <source>On the %n held-out image(s): %1.</source>
        <translation>
            <numerusform>Na %n izostavljenoj slici: %1.</numerusform>
            <numerusform>Na %n izostavljene slike: %1.</numerusform>
            <numerusform>Na %n izostavljenih slika: %1.</numerusform>
        </translation>
    </message>
</context>
</TS>
