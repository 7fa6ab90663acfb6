<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="hr_HR">
<context>
    <name>tandem::DetectionView</name>
    <message>
        <source>Open an image to run the cascades on it.</source>
        <translation>Otvorite sliku da biste na njoj pokrenuli kaskade.</translation>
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
        <source>All cascades</source>
        <translation>Sve kaskade</translation>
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
        <source>Detecting...</source>
        <translation>Detekcija...</translation>
    </message>
    <message>
        <source>%1x%2 at (%3, %4)</source>
        <translation>%1x%2 na (%3, %4)</translation>
    </message>
    <message>
        <source>Hit: %1 with %2 neighbours (class: %3)</source>
        <translation>Pogodak: %1 s %2 susjeda (klasa: %3)</translation>
    </message>
    <message>
        <source>No hit: best is %1 with %2 neighbours, not more than %3</source>
        <translation>Nema pogotka: najbolja je %1 s %2 susjeda, ne više od %3</translation>
    </message>
    <message>
        <source>No cascade found anything.</source>
        <translation>Nijedna kaskada nije ništa pronašla.</translation>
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
        <source>Simulation ended</source>
        <translation>Simulacija je završena</translation>
    </message>
    <message>
        <source>Simulation stopped: %1</source>
        <translation>Simulacija je zaustavljena: %1</translation>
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
        <source>t %1 s | distance true %2, raw %3, EKF %4 cm | offset true %5, EKF %6 cm | yaw true %7°, seen %8° | %9 fps, detection %10 ms, %11 dropped</source>
        <translation>t %1 s | udaljenost stvarna %2, izmjerena %3, EKF %4 cm | pomak stvarni %5, EKF %6 cm | zakret stvarni %7°, viđen %8° | %9 sl/s, detekcija %10 ms, %11 odbačeno</translation>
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
        <source>&amp;Pause Plots</source>
        <translation>&amp;Zaustavi grafove</translation>
    </message>
</context>
<context>
    <name>tandem::NeighbourPlot</name>
    <message>
        <source>Time (s)</source>
        <translation>Vrijeme (s)</translation>
    </message>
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
</TS>
