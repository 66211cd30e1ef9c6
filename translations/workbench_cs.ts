<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="cs_CZ">
<context>
    <name>FieldErrorText</name>
    <message>
        <source>SLOPE</source>
        <translation>SLOPE</translation>
    </message>
    <message>
        <source>NINCR</source>
        <translation>NINCR</translation>
    </message>
    <message>
        <source>divider</source>
        <translation>dělitel</translation>
    </message>
    <message>
        <source>padding</source>
        <translation>doplnění nulami</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>práh</translation>
    </message>
    <message>
        <source>guard cells</source>
        <translation>ochranné buňky</translation>
    </message>
    <message>
        <source>training cells</source>
        <translation>trénovací buňky</translation>
    </message>
    <message>
        <source>false-alarm probability</source>
        <translation>pravděpodobnost falešného poplachu</translation>
    </message>
    <message>
        <source>OS-CFAR rank</source>
        <translation>pořadí OS-CFAR</translation>
    </message>
    <message>
        <source>%1 %2 is out of range; allowed %3 to %4</source>
        <translation>%1 %2 je mimo rozsah; povoleno %3 až %4</translation>
    </message>
    <message>
        <source>samples %1 is below the minimum of %2</source>
        <translation>počet vzorků %1 je pod minimem %2</translation>
    </message>
    <message>
        <source>bandwidth must be a positive number of Hz</source>
        <translation>šířka pásma musí být kladný počet Hz</translation>
    </message>
    <message>
        <source>bandwidth %1 Hz with NINCR %2 gives STEP 0; the smallest bandwidth is %3 Hz (NINCR x 6103.515625 Hz, STEP 1)</source>
        <translation>šířka pásma %1 Hz s NINCR %2 dává STEP 0; nejmenší šířka pásma je %3 Hz (NINCR x 6103,515625 Hz, STEP 1)</translation>
    </message>
    <message>
        <source>bandwidth %1 Hz exceeds the 250 MHz ISM band (24.000-24.250 GHz)</source>
        <translation>šířka pásma %1 Hz přesahuje pásmo ISM 250 MHz (24,000–24,250 GHz)</translation>
    </message>
    <message>
        <source>FSTART %1 sweeps %2-%3 GHz, outside the 24.000-24.250 GHz band; allowed FSTART %4 to %5 for this bandwidth</source>
        <translation>FSTART %1 rozmítá %2–%3 GHz, mimo pásmo 24,000–24,250 GHz; pro tuto šířku pásma je povoleno FSTART %4 až %5</translation>
    </message>
    <message>
        <source>samples %1 x divider %2 = %3 exceeds the %4-sample capture buffer; allowed at most %5 samples with divider %6</source>
        <translation>vzorky %1 x dělitel %2 = %3 přesahuje záznamovou paměť o %4 vzorcích; s dělitelem %6 je povoleno nejvýše %5 vzorků</translation>
    </message>
    <message>
        <source>per-ramp processing needs at least 8 valid samples per ramp; this configuration has %1 samples per ramp and %2 invalid</source>
        <translation>zpracování po rampách potřebuje aspoň 8 platných vzorků na rampu; toto nastavení má %1 vzorků na rampu a %2 neplatné</translation>
    </message>
    <message>
        <source>per-ramp processing needs at least one whole ramp; the capture holds %1</source>
        <translation>zpracování po rampách potřebuje aspoň jednu celou rampu; záznam obsahuje %1</translation>
    </message>
    <message>
        <source>a configuration must be a JSON object</source>
        <translation>nastavení musí být objekt JSON</translation>
    </message>
    <message>
        <source>unknown configuration key &quot;%1&quot;</source>
        <translation>neznámý klíč nastavení &quot;%1&quot;</translation>
    </message>
    <message>
        <source>%1: %2 is not valid; expected %3</source>
        <translation>%1: %2 není platné; očekáváno %3</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>no answer from %1:%2 within %3 ms</source>
        <translation>žádná odpověď od %1:%2 do %3 ms</translation>
    </message>
    <message>
        <source>connecting to %1:%2</source>
        <translation>připojuji se k %1:%2</translation>
    </message>
    <message>
        <source>*IDN? failed: %1</source>
        <translation>*IDN? selhalo: %1</translation>
    </message>
    <message>
        <source>%1:%2 is not a Lambda radar server (*IDN? answered &quot;%3&quot;)</source>
        <translation>%1:%2 není radarový server Lambda (*IDN? odpověděl „%3“)</translation>
    </message>
    <message>
        <source>connected to %1</source>
        <translation>připojeno k %1</translation>
    </message>
    <message>
        <source>connection lost: %1</source>
        <translation>spojení ztraceno: %1</translation>
    </message>
    <message>
        <source>cannot connect to %1:%2: %3</source>
        <translation>nelze se připojit k %1:%2: %3</translation>
    </message>
    <message>
        <source>the server closed the connection</source>
        <translation>server ukončil spojení</translation>
    </message>
    <message>
        <source>unexpected answer &quot;%1&quot;</source>
        <translation>neočekávaná odpověď „%1“</translation>
    </message>
    <message>
        <source>the server refused the token: %1</source>
        <translation>server odmítl token: %1</translation>
    </message>
    <message>
        <source>the server needs a token</source>
        <translation>server vyžaduje token</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>connection dropped: %1</source>
        <translation>spojení ukončeno: %1</translation>
    </message>
    <message>
        <source>connection dropped: the server sent more than %1 bytes nobody asked for</source>
        <translation>spojení ukončeno: server poslal víc než %1 bajtů, o které nikdo nežádal</translation>
    </message>
</context>
<context>
    <name>radar::client::RadarClient</name>
    <message>
        <source>disconnected</source>
        <translation>odpojeno</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>nepřipojeno</translation>
    </message>
    <message>
        <source>the server&apos;s configuration is not a JSON object with config_id</source>
        <translation>konfigurace serveru není objekt JSON s config_id</translation>
    </message>
    <message>
        <source>another connection holds the lock</source>
        <translation>zámek drží jiné spojení</translation>
    </message>
</context>
<context>
    <name>radar::widgets::ColorMap</name>
    <message>
        <source>Viridis</source>
        <translation>Viridis</translation>
    </message>
    <message>
        <source>Turbo</source>
        <translation>Turbo</translation>
    </message>
    <message>
        <source>Grey</source>
        <translation>Šedá</translation>
    </message>
</context>
<context>
    <name>radar::widgets::ConnectionModel</name>
    <message>
        <source>Address &quot;%1&quot; is not HOST:PORT, e.g. 127.0.0.1:5025</source>
        <translation>Adresa „%1“ není ve tvaru HOST:PORT, např. 127.0.0.1:5025</translation>
    </message>
    <message>
        <source>Port &quot;%1&quot; is not allowed; use a number 1-65535</source>
        <translation>Port „%1“ není přípustný; použijte číslo 1–65535</translation>
    </message>
    <message>
        <source>Host &quot;%1&quot; is not a host name or address (IPv6 goes in brackets: [::1]:5025)</source>
        <translation>„%1“ není název ani adresa počítače (IPv6 patří do hranatých závorek: [::1]:5025)</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>Odpojeno</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>Připojování</translation>
    </message>
    <message>
        <source>Connected</source>
        <translation>Připojeno</translation>
    </message>
    <message>
        <source>Connection lost</source>
        <translation>Spojení ztraceno</translation>
    </message>
    <message>
        <source>Refused</source>
        <translation>Odmítnuto</translation>
    </message>
    <message>
        <source>Authentication failed</source>
        <translation>Ověření selhalo</translation>
    </message>
    <message>
        <source>Incompatible server</source>
        <translation>Nekompatibilní server</translation>
    </message>
    <message>
        <source>(retrying in %1 s)</source>
        <translation>(nový pokus za %1 s)</translation>
    </message>
    <message>
        <source>No connection to %1 (%2). Retrying automatically, attempt %3.</source>
        <translation>Bez spojení s %1 (%2). Automaticky zkouším znovu, pokus %3.</translation>
    </message>
    <message>
        <source>The server %1 wants the right token (%2). Enter it and connect again.</source>
        <translation>Server %1 vyžaduje správný token (%2). Zadejte ho a připojte se znovu.</translation>
    </message>
    <message>
        <source>The server %1 does not speak this protocol (%2).</source>
        <translation>Server %1 nemluví tímto protokolem (%2).</translation>
    </message>
</context>
<context>
    <name>radar::widgets::ConnectionPanel</name>
    <message>
        <source>Connect</source>
        <translation>Připojit</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Odpojit</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>neznámý</translation>
    </message>
    <message>
        <source>Request lock</source>
        <translation>Zamknout</translation>
    </message>
    <message>
        <source>Release lock</source>
        <translation>Odemknout</translation>
    </message>
    <message>
        <source>host:port, e.g. 127.0.0.1:5025</source>
        <translation>host:port, např. 127.0.0.1:5025</translation>
    </message>
    <message>
        <source>only if the server asks for one</source>
        <translation>jen pokud ho server vyžaduje</translation>
    </message>
    <message>
        <source>Exclusive control: other clients cannot change the configuration</source>
        <translation>Výhradní řízení: ostatní klienti nemohou měnit konfiguraci</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Adresa</translation>
    </message>
    <message>
        <source>Token</source>
        <translation>Token</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Stav</translation>
    </message>
    <message>
        <source>Server</source>
        <translation>Server</translation>
    </message>
    <message>
        <source>Lock</source>
        <translation>Zámek</translation>
    </message>
    <message>
        <source>held by this workbench</source>
        <translation>drží tento workbench</translation>
    </message>
    <message>
        <source>not held</source>
        <translation>nedržen</translation>
    </message>
</context>
<context>
    <name>radar::widgets::DevicesPanel</name>
    <message>
        <source>Pose (newest frame)</source>
        <translation>Poloha (nejnovější snímek)</translation>
    </message>
    <message>
        <source>no frame yet</source>
        <translation>zatím žádný snímek</translation>
    </message>
    <message>
        <source>Pan-tilt unit</source>
        <translation>Otočná hlavice</translation>
    </message>
    <message>
        <source> deg</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>Najet</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>Otočení</translation>
    </message>
    <message>
        <source>Tilt</source>
        <translation>Náklon</translation>
    </message>
    <message>
        <source>Jog step</source>
        <translation>Krok</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Vlevo</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Vpravo</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Nahoru</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Dolů</translation>
    </message>
    <message>
        <source>Sweeper</source>
        <translation>Rozmítací plošina</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Amplitude</source>
        <translation>Amplituda</translation>
    </message>
    <message>
        <source>Period</source>
        <translation>Perioda</translation>
    </message>
    <message>
        <source>Scan on</source>
        <translation>Rozmítat</translation>
    </message>
    <message>
        <source>Scan off</source>
        <translation>Zastavit rozmítání</translation>
    </message>
    <message>
        <source>Set angle</source>
        <translation>Nastavit úhel</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>Úhel</translation>
    </message>
    <message>
        <source>Linear stage</source>
        <translation>Lineární posuv</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Move</source>
        <translation>Posunout</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Poloha</translation>
    </message>
    <message>
        <source>x %1 m, y %2 m, z %3 m, heading %4 deg</source>
        <translation>x %1 m, y %2 m, z %3 m, kurz %4 °</translation>
    </message>
    <message>
        <source>pose unknown</source>
        <translation>poloha neznámá</translation>
    </message>
    <message>
        <source>pan %1 deg, tilt %2 deg, sweeper %3 deg</source>
        <translation>otočení %1 °, náklon %2 °, plošina %3 °</translation>
    </message>
</context>
<context>
    <name>radar::widgets::IfPlot</name>
    <message>
        <source>IF signal</source>
        <translation>Signál mezifrekvence</translation>
    </message>
    <message>
        <source>Time (ms)</source>
        <translation>Čas (ms)</translation>
    </message>
    <message>
        <source>ADC code</source>
        <translation>Kód ADC</translation>
    </message>
</context>
<context>
    <name>radar::widgets::MapPainter</name>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
    <message>
        <source>free - occupied, grey unknown</source>
        <translation>volné – obsazené, šedá neznámé</translation>
    </message>
    <message>
        <source>p_min 0 - %1</source>
        <translation>p_min 0–%1</translation>
    </message>
    <message>
        <source>scanned directions 1 - %1</source>
        <translation>skenované směry 1–%1</translation>
    </message>
    <message>
        <source>normals</source>
        <translation>normály</translation>
    </message>
    <message>
        <source>normals (zoom in)</source>
        <translation>normály (přibližte)</translation>
    </message>
    <message>
        <source>trajectory</source>
        <translation>trajektorie</translation>
    </message>
    <message>
        <source>robot and sensor cone</source>
        <translation>robot a kužel senzoru</translation>
    </message>
    <message>
        <source>targets of the last frame</source>
        <translation>cíle posledního snímku</translation>
    </message>
    <message>
        <source>grid %1</source>
        <translation>mřížka %1</translation>
    </message>
</context>
<context>
    <name>radar::widgets::MapView</name>
    <message>
        <source>Occupancy</source>
        <translation>Obsazenost</translation>
    </message>
    <message>
        <source>Confidence bound p_min</source>
        <translation>Mez spolehlivosti p_min</translation>
    </message>
    <message>
        <source>Normals</source>
        <translation>Normály</translation>
    </message>
    <message>
        <source>Scanned directions</source>
        <translation>Skenované směry</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>Trajektorie</translation>
    </message>
    <message>
        <source>Robot and sensor cone</source>
        <translation>Robot a kužel senzoru</translation>
    </message>
    <message>
        <source>Targets</source>
        <translation>Cíle</translation>
    </message>
    <message>
        <source>Metric grid</source>
        <translation>Metrická mřížka</translation>
    </message>
    <message>
        <source>x %1 m, y %2 m</source>
        <translation>x %1 m, y %2 m</translation>
    </message>
    <message>
        <source>%1: outside the map</source>
        <translation>%1: mimo mapu</translation>
    </message>
    <message>
        <source>%1: not scanned</source>
        <translation>%1: nikdy neskenováno</translation>
    </message>
    <message>
        <source>%1: p(O) %2</source>
        <translation>%1: p(O) %2</translation>
    </message>
    <message>
        <source>, p_min %1</source>
        <translation>, p_min %1</translation>
    </message>
    <message>
        <source>, normal %1 deg</source>
        <translation>, normála %1°</translation>
    </message>
    <message>
        <source>, scanned from %1 of %2 directions</source>
        <translation>, skenováno z %1 směrů z %2</translation>
    </message>
    <message>
        <source>%1: cannot write the PNG file</source>
        <translation>%1: soubor PNG nelze zapsat</translation>
    </message>
    <message>
        <source>there is no map to export</source>
        <translation>není žádná mapa k exportu</translation>
    </message>
    <message>
        <source>No map yet: start a drive, replay a recording or connect to a robot</source>
        <translation>Zatím žádná mapa: spusťte jízdu, přehrajte záznam nebo se připojte k robotu</translation>
    </message>
</context>
<context>
    <name>radar::widgets::ParameterPanel</name>
    <message>
        <source>&amp;Apply</source>
        <translation>&amp;Použít</translation>
    </message>
    <message>
        <source>Send the configuration to the radar (Ctrl+Return)</source>
        <translation>Odeslat konfiguraci do radaru (Ctrl+Enter)</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Vrátit</translation>
    </message>
    <message>
        <source>Back to the configuration the radar runs</source>
        <translation>Zpět ke konfiguraci, se kterou radar běží</translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation>Výchozí</translation>
    </message>
    <message>
        <source>The protocol&apos;s defaults, the thesis&apos; best combination</source>
        <translation>Výchozí hodnoty protokolu, nejlepší kombinace z diplomové práce</translation>
    </message>
    <message>
        <source>Not applied yet.</source>
        <translation>Zatím nepoužito.</translation>
    </message>
    <message>
        <source>Applying...</source>
        <translation>Používám…</translation>
    </message>
    <message>
        <source>DDS sweep</source>
        <translation>Rozmítání DDS</translation>
    </message>
    <message>
        <source>Pattern</source>
        <translation>Průběh</translation>
    </message>
    <message>
        <source>Saw</source>
        <translation>Pila</translation>
    </message>
    <message>
        <source>Triangle</source>
        <translation>Trojúhelník</translation>
    </message>
    <message>
        <source>FSTART register: start frequency = 6103.515625 Hz x FSTART</source>
        <translation>Registr FSTART: počáteční kmitočet = 6103,515625 Hz × FSTART</translation>
    </message>
    <message>
        <source>FSTART</source>
        <translation>FSTART</translation>
    </message>
    <message>
        <source>SLOPE register: 20 ns x SLOPE per frequency step</source>
        <translation>Registr SLOPE: 20 ns × SLOPE na kmitočtový krok</translation>
    </message>
    <message>
        <source>SLOPE</source>
        <translation>SLOPE</translation>
    </message>
    <message>
        <source>NINCR register: frequency steps per ramp</source>
        <translation>Registr NINCR: kmitočtových kroků na rampu</translation>
    </message>
    <message>
        <source>NINCR</source>
        <translation>NINCR</translation>
    </message>
    <message>
        <source> MHz</source>
        <translation> MHz</translation>
    </message>
    <message>
        <source>Sweep bandwidth; the server derives STEP from it</source>
        <translation>Šířka rozmítaného pásma; server z ní odvodí STEP</translation>
    </message>
    <message>
        <source>Bandwidth</source>
        <translation>Šířka pásma</translation>
    </message>
    <message>
        <source>ADC and processing</source>
        <translation>ADC a zpracování</translation>
    </message>
    <message>
        <source>Decimation: sample rate = 590 ksps / divider</source>
        <translation>Decimace: vzorkovací kmitočet = 590 kS/s / dělitel</translation>
    </message>
    <message>
        <source>Divider</source>
        <translation>Dělitel</translation>
    </message>
    <message>
        <source>Samples per capture; samples x divider at most 16384</source>
        <translation>Vzorků na záznam; vzorky × dělitel nejvýše 16384</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Vzorky</translation>
    </message>
    <message>
        <source>Window</source>
        <translation>Okno</translation>
    </message>
    <message>
        <source>Rectangular</source>
        <translation>Obdélníkové</translation>
    </message>
    <message>
        <source>Hann</source>
        <translation>Hannovo</translation>
    </message>
    <message>
        <source>Hamming</source>
        <translation>Hammingovo</translation>
    </message>
    <message>
        <source>Blackman</source>
        <translation>Blackmanovo</translation>
    </message>
    <message>
        <source>Zero-padding factor: FFT length = samples x padding</source>
        <translation>Doplnění nulami: délka FFT = vzorky × doplnění</translation>
    </message>
    <message>
        <source>Padding</source>
        <translation>Doplnění nulami</translation>
    </message>
    <message>
        <source>Ramps</source>
        <translation>Rampy</translation>
    </message>
    <message>
        <source>Whole capture</source>
        <translation>Celý záznam</translation>
    </message>
    <message>
        <source>Per ramp</source>
        <translation>Po rampách</translation>
    </message>
    <message>
        <source>Detector</source>
        <translation>Detektor</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Režim</translation>
    </message>
    <message>
        <source>Maximum</source>
        <translation>Maximum</translation>
    </message>
    <message>
        <source>Threshold</source>
        <translation>Práh</translation>
    </message>
    <message>
        <source>CFAR</source>
        <translation>CFAR</translation>
    </message>
    <message>
        <source> dBFS</source>
        <translation> dBFS</translation>
    </message>
    <message>
        <source>CFAR kind</source>
        <translation>Druh CFAR</translation>
    </message>
    <message>
        <source>Cell averaging</source>
        <translation>Průměrování buněk (CA)</translation>
    </message>
    <message>
        <source>Ordered statistic</source>
        <translation>Pořadová statistika (OS)</translation>
    </message>
    <message>
        <source>Guard cells</source>
        <translation>Ochranné buňky</translation>
    </message>
    <message>
        <source>Training cells</source>
        <translation>Trénovací buňky</translation>
    </message>
    <message>
        <source>False-alarm probability of the CFAR, e.g. 1e-4</source>
        <translation>Pravděpodobnost falešného poplachu CFAR, např. 1e-4</translation>
    </message>
    <message>
        <source>false-alarm probability &quot;%1&quot; is not a number; use e.g. 1e-4</source>
        <translation>pravděpodobnost falešného poplachu „%1“ není číslo; zadejte např. 1e-4</translation>
    </message>
    <message>
        <source>False-alarm prob.</source>
        <translation>Pravd. fal. poplachu</translation>
    </message>
    <message>
        <source>k of the OS-CFAR; 0 = three quarters of the training cells</source>
        <translation>k pro OS-CFAR; 0 = tři čtvrtiny trénovacích buněk</translation>
    </message>
    <message>
        <source>OS rank</source>
        <translation>Pořadí OS</translation>
    </message>
    <message>
        <source>Search the 1-32 kHz band only</source>
        <translation>Hledat jen v pásmu 1–32 kHz</translation>
    </message>
    <message>
        <source>Derived</source>
        <translation>Odvozené hodnoty</translation>
    </message>
    <message>
        <source>Range resolution c/2B</source>
        <translation>Rozlišení vzdálenosti c/2B</translation>
    </message>
    <message>
        <source>Range per FFT bin</source>
        <translation>Vzdálenost na bin FFT</translation>
    </message>
    <message>
        <source>Minimum range (1 kHz)</source>
        <translation>Nejmenší vzdálenost (1 kHz)</translation>
    </message>
    <message>
        <source>Maximum range</source>
        <translation>Největší vzdálenost</translation>
    </message>
    <message>
        <source>Sweep time</source>
        <translation>Doba rozmítání</translation>
    </message>
    <message>
        <source>Real bandwidth (STEP)</source>
        <translation>Skutečná šířka pásma (STEP)</translation>
    </message>
    <message>
        <source>Carrier</source>
        <translation>Nosná</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>Vzorkovací kmitočet</translation>
    </message>
    <message>
        <source>FFT length</source>
        <translation>Délka FFT</translation>
    </message>
    <message>
        <source>Capture time</source>
        <translation>Doba záznamu</translation>
    </message>
    <message>
        <source>Ramps per capture</source>
        <translation>Ramp na záznam</translation>
    </message>
    <message>
        <source>Expected frame rate</source>
        <translation>Očekávaná snímková frekvence</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Poznámky</translation>
    </message>
    <message>
        <source>Presets: built-in ones first, then yours</source>
        <translation>Předvolby: nejprve vestavěné, pak vaše</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>Načíst</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>Uložit…</translation>
    </message>
    <message>
        <source>Import...</source>
        <translation>Import…</translation>
    </message>
    <message>
        <source>Export...</source>
        <translation>Export…</translation>
    </message>
    <message>
        <source>Put the preset&apos;s values into the fields; Apply sends them</source>
        <translation>Vloží hodnoty předvolby do polí; Použít je odešle</translation>
    </message>
    <message>
        <source>Save the fields as a user preset</source>
        <translation>Uložit pole jako uživatelskou předvolbu</translation>
    </message>
    <message>
        <source>Load a preset from a JSON file</source>
        <translation>Načíst předvolbu ze souboru JSON</translation>
    </message>
    <message>
        <source>Write the fields to a JSON file</source>
        <translation>Zapsat pole do souboru JSON</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>Předvolba</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>%1 MHz (STEP %2)</source>
        <translation>%1 MHz (STEP %2)</translation>
    </message>
    <message>
        <source>%1 GHz</source>
        <translation>%1 GHz</translation>
    </message>
    <message>
        <source>%1 kHz</source>
        <translation>%1 kHz</translation>
    </message>
    <message>
        <source>%1 (%2 bins)</source>
        <translation>%1 (%2 binů)</translation>
    </message>
    <message>
        <source>%1 frames/s</source>
        <translation>%1 snímků/s</translation>
    </message>
    <message>
        <source>none</source>
        <translation>žádné</translation>
    </message>
    <message>
        <source>Radar runs config_id %1</source>
        <translation>Radar běží s config_id %1</translation>
    </message>
    <message>
        <source>Applied: %1</source>
        <translation>Použito: %1</translation>
    </message>
    <message>
        <source>Refused by the radar: %1</source>
        <translation>Radar odmítl: %1</translation>
    </message>
    <message>
        <source>%1 (user)</source>
        <translation>%1 (uživatelská)</translation>
    </message>
    <message>
        <source>Some presets could not be read: %1</source>
        <translation>Některé předvolby nelze přečíst: %1</translation>
    </message>
    <message>
        <source>Save preset</source>
        <translation>Uložit předvolbu</translation>
    </message>
    <message>
        <source>Preset name:</source>
        <translation>Název předvolby:</translation>
    </message>
    <message>
        <source>Preset &quot;%1&quot; saved in %2</source>
        <translation>Předvolba „%1“ uložena do %2</translation>
    </message>
    <message>
        <source>Import preset</source>
        <translation>Importovat předvolbu</translation>
    </message>
    <message>
        <source>JSON files (*.json)</source>
        <translation>Soubory JSON (*.json)</translation>
    </message>
    <message>
        <source>Preset not loaded: %1</source>
        <translation>Předvolba nenačtena: %1</translation>
    </message>
    <message>
        <source>Export preset</source>
        <translation>Exportovat předvolbu</translation>
    </message>
    <message>
        <source>Written to %1</source>
        <translation>Zapsáno do %1</translation>
    </message>
    <message>
        <source>Apply needs a connected radar</source>
        <translation>Použít lze jen s připojeným radarem</translation>
    </message>
    <message>
        <source>Fix the fields marked red first</source>
        <translation>Nejprve opravte pole označená červeně</translation>
    </message>
</context>
<context>
    <name>radar::widgets::PresetStore</name>
    <message>
        <source>Default: thesis settings, per ramp</source>
        <translation>Výchozí: nastavení z práce, po rampách</translation>
    </message>
    <message>
        <source>Thesis: whole capture (Table 4.1)</source>
        <translation>Práce: celý záznam (tabulka 4.1)</translation>
    </message>
    <message>
        <source>Fine range grid (Hann, padding 8)</source>
        <translation>Jemná vzdálenostní mřížka (Hann, doplnění 8)</translation>
    </message>
    <message>
        <source>Longer reach (divider 16, Hann)</source>
        <translation>Delší dosah (dělitel 16, Hann)</translation>
    </message>
    <message>
        <source>Fast frames (half capture)</source>
        <translation>Rychlé snímky (poloviční záznam)</translation>
    </message>
    <message>
        <source>Preset name &quot;%1&quot; is not allowed; use 1-64 letters, digits, spaces, &apos;.&apos;, &apos;+&apos;, &apos;-&apos; or &apos;_&apos;, starting with a letter or digit</source>
        <translation>Název předvolby „%1“ není přípustný; použijte 1–64 písmen, číslic, mezer, „.“, „+“, „-“ nebo „_“, na začátku písmeno nebo číslici</translation>
    </message>
    <message>
        <source>Cannot create the preset folder %1</source>
        <translation>Nelze vytvořit složku předvoleb %1</translation>
    </message>
    <message>
        <source>The configuration is not valid and was not saved: %1</source>
        <translation>Konfigurace není platná a nebyla uložena: %1</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Nelze zapsat %1: %2</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>Nelze číst %1: %2</translation>
    </message>
    <message>
        <source>%1 is not valid JSON; a preset is a JSON object of configuration keys</source>
        <translation>%1 není platný JSON; předvolba je objekt JSON s klíči konfigurace</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>radar::widgets::ProfilePlot</name>
    <message>
        <source>%1 not set</source>
        <translation>%1 nenastaven</translation>
    </message>
    <message>
        <source>%1 %2 m %3 dB</source>
        <translation>%1 %2 m %3 dB</translation>
    </message>
    <message>
        <source>B-A %1 m %2 dB</source>
        <translation>B-A %1 m %2 dB</translation>
    </message>
    <message>
        <source>Min hold</source>
        <translation>Držení minima</translation>
    </message>
    <message>
        <source>Peak hold</source>
        <translation>Držení špiček</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Živě</translation>
    </message>
    <message>
        <source>Average</source>
        <translation>Průměr</translation>
    </message>
    <message>
        <source>Detections</source>
        <translation>Detekce</translation>
    </message>
    <message>
        <source>Range (m)</source>
        <translation>Vzdálenost (m)</translation>
    </message>
    <message>
        <source>Level (dBFS)</source>
        <translation>Úroveň (dBFS)</translation>
    </message>
    <message>
        <source>Amplitude (full scale = 1)</source>
        <translation>Amplituda (plný rozsah = 1)</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>Cursor %1 m %2 dB</source>
        <translation>Kurzor %1 m %2 dB</translation>
    </message>
    <message>
        <source>Set marker A here</source>
        <translation>Sem značku A</translation>
    </message>
    <message>
        <source>Set marker B here</source>
        <translation>Sem značku B</translation>
    </message>
    <message>
        <source>Clear markers</source>
        <translation>Smazat značky</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Obnovit pohled</translation>
    </message>
</context>
<context>
    <name>radar::widgets::ProfileView</name>
    <message>
        <source>Average</source>
        <translation>Průměr</translation>
    </message>
    <message>
        <source>Peak hold</source>
        <translation>Držení špiček</translation>
    </message>
    <message>
        <source>Min hold</source>
        <translation>Držení minima</translation>
    </message>
    <message>
        <source>dB</source>
        <translation>dB</translation>
    </message>
    <message>
        <source>Linear</source>
        <translation>Lineárně</translation>
    </message>
    <message>
        <source>Level scale</source>
        <translation>Stupnice úrovně</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Averaging time constant: the same smoothing at any frame rate</source>
        <translation>Časová konstanta průměrování: stejné vyhlazení při každé snímkové frekvenci</translation>
    </message>
    <message>
        <source> dB/s</source>
        <translation> dB/s</translation>
    </message>
    <message>
        <source>Peak hold decay; 0 holds forever</source>
        <translation>Pokles držených špiček; 0 drží trvale</translation>
    </message>
    <message>
        <source> dB</source>
        <translation> dB</translation>
    </message>
    <message>
        <source>Reference level: the top of the level axis</source>
        <translation>Referenční úroveň: horní okraj osy úrovně</translation>
    </message>
    <message>
        <source>Dynamic range shown below the reference level</source>
        <translation>Dynamický rozsah zobrazený pod referenční úrovní</translation>
    </message>
    <message>
        <source>Reset holds</source>
        <translation>Vynulovat držení</translation>
    </message>
    <message>
        <source>Ref</source>
        <translation>Ref</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>Rozsah</translation>
    </message>
    <message>
        <source>Move the mouse over the plot for a readout; A/B set markers, R resets the view.</source>
        <translation>Najeďte myší nad graf pro odečet; A/B nastaví značky, R obnoví pohled.</translation>
    </message>
</context>
<context>
    <name>radar::widgets::RecordingPanel</name>
    <message>
        <source>Record</source>
        <translation>Nahrávat</translation>
    </message>
    <message>
        <source>...</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose the recording file</source>
        <translation>Vybrat soubor záznamu</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Soubor</translation>
    </message>
    <message>
        <source>Start or stop recording the frames (Ctrl+R)</source>
        <translation>Spustit nebo zastavit nahrávání snímků (Ctrl+R)</translation>
    </message>
    <message>
        <source>Record to</source>
        <translation>Nahrávat do</translation>
    </message>
    <message>
        <source>Recordings (*.sqlite)</source>
        <translation>Záznamy (*.sqlite)</translation>
    </message>
    <message>
        <source>Enter a file name for the recording first</source>
        <translation>Nejprve zadejte název souboru záznamu</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Přehrávání</translation>
    </message>
    <message>
        <source>Open...</source>
        <translation>Otevřít…</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Přehrát</translation>
    </message>
    <message>
        <source>Replay speed</source>
        <translation>Rychlost přehrávání</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>Smyčka</translation>
    </message>
    <message>
        <source>Drag to seek</source>
        <translation>Tažením se posunete</translation>
    </message>
    <message>
        <source>Open recording</source>
        <translation>Otevřít záznam</translation>
    </message>
    <message>
        <source>Recordings (*.sqlite);;All files (*)</source>
        <translation>Záznamy (*.sqlite);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pozastavit</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Poznámka</translation>
    </message>
    <message>
        <source>e.g. corner reflector moved to 4 m</source>
        <translation>např. koutový odražeč posunut na 4 m</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Přidat</translation>
    </message>
    <message>
        <source>Adds the note to the recording at the current time</source>
        <translation>Přidá poznámku do záznamu v aktuálním čase</translation>
    </message>
    <message>
        <source>The note is empty; type the annotation first</source>
        <translation>Poznámka je prázdná; nejprve ji napište</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Zastavit</translation>
    </message>
    <message>
        <source>recording %1 s, %2 frames</source>
        <translation>nahrávám %1 s, %2 snímků</translation>
    </message>
    <message>
        <source>stopped after %1 s, %2 frames</source>
        <translation>zastaveno po %1 s, %2 snímků</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>nečinné</translation>
    </message>
</context>
<context>
    <name>radar::widgets::WaterfallView</name>
    <message>
        <source>Levels of the profile</source>
        <translation>Úrovně profilu</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pozastavit</translation>
    </message>
    <message>
        <source>Colour map</source>
        <translation>Barevná mapa</translation>
    </message>
    <message>
        <source> dB</source>
        <translation> dB</translation>
    </message>
    <message>
        <source>Level shown in the lowest colour</source>
        <translation>Úroveň zobrazená nejnižší barvou</translation>
    </message>
    <message>
        <source>Level shown in the highest colour</source>
        <translation>Úroveň zobrazená nejvyšší barvou</translation>
    </message>
    <message>
        <source> rows</source>
        <translation> řádků</translation>
    </message>
    <message>
        <source>History length: one row per frame</source>
        <translation>Délka historie: jeden řádek na snímek</translation>
    </message>
    <message>
        <source>Freeze the waterfall (frames are still counted and processed)</source>
        <translation>Zmrazit vodopád (snímky se dál počítají a zpracovávají)</translation>
    </message>
    <message>
        <source>to</source>
        <translation>do</translation>
    </message>
    <message>
        <source>Move the mouse over the waterfall for range, time and level.</source>
        <translation>Najeďte myší nad vodopád pro vzdálenost, čas a úroveň.</translation>
    </message>
    <message>
        <source>The top level must be above the bottom level; the colours keep %1 to %2 dB</source>
        <translation>Horní úroveň musí být nad dolní; barvy zůstávají %1 až %2 dB</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Pokračovat</translation>
    </message>
</context>
<context>
    <name>radar::widgets::WaterfallWidget</name>
    <message>
        <source>Range (m)</source>
        <translation>Vzdálenost (m)</translation>
    </message>
    <message>
        <source>Time ago (s)</source>
        <translation>Před (s)</translation>
    </message>
    <message>
        <source>dB</source>
        <translation>dB</translation>
    </message>
    <message>
        <source>%1 m, no data</source>
        <translation>%1 m, žádná data</translation>
    </message>
    <message>
        <source>%1 m, %2 s ago, %3 dB</source>
        <translation>%1 m, před %2 s, %3 dB</translation>
    </message>
</context>
<context>
    <name>radar::workbench::AboutDialog</name>
    <message>
        <source>&lt;h3&gt;Radar workbench %1&lt;/h3&gt;&lt;p&gt;Live lab tuning of the IGEP Radar Lambda 24 GHz FMCW sensor.&lt;/p&gt;&lt;p&gt;Qt %2 (built with %3), QCustomPlot %4, %5&lt;/p&gt;&lt;p&gt;Radar server: %6&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Radarový workbench %1&lt;/h3&gt;&lt;p&gt;Živé laboratorní ladění 24GHz FMCW senzoru IGEP Radar Lambda.&lt;/p&gt;&lt;p&gt;Qt %2 (sestaveno s %3), QCustomPlot %4, %5&lt;/p&gt;&lt;p&gt;Radarový server: %6&lt;/p&gt;</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>nepřipojeno</translation>
    </message>
    <message>
        <source>About the radar workbench</source>
        <translation>O radarovém workbenchi</translation>
    </message>
</context>
<context>
    <name>radar::workbench::MainWindow</name>
    <message>
        <source>Radar workbench</source>
        <translation>Radarový workbench</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Spojení</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parametry</translation>
    </message>
    <message>
        <source>IF signal</source>
        <translation>Signál mezifrekvence</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Zařízení</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Nahrávání</translation>
    </message>
    <message>
        <source>Recording to %1</source>
        <translation>Nahrávám do %1</translation>
    </message>
    <message>
        <source>Recording saved: %1 (%2 frames)</source>
        <translation>Záznam uložen: %1 (%2 snímků)</translation>
    </message>
    <message>
        <source>Note added: %1</source>
        <translation>Poznámka přidána: %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Soubor</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Ukončit</translation>
    </message>
    <message>
        <source>&amp;Radar</source>
        <translation>&amp;Radar</translation>
    </message>
    <message>
        <source>&amp;Reconnect</source>
        <translation>&amp;Znovu připojit</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Odpojit</translation>
    </message>
    <message>
        <source>Request &amp;lock</source>
        <translation>&amp;Zamknout</translation>
    </message>
    <message>
        <source>Re&amp;lease lock</source>
        <translation>Ode&amp;mknout</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Zobrazení</translation>
    </message>
    <message>
        <source>&amp;Pause waterfall</source>
        <translation>&amp;Pozastavit vodopád</translation>
    </message>
    <message>
        <source>Reset &amp;holds</source>
        <translation>Vynulovat &amp;držení</translation>
    </message>
    <message>
        <source>Reset plot &amp;views</source>
        <translation>Obnovit &amp;pohledy grafů</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Jazyk</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Nápověda</translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation>&amp;Uživatelská příručka</translation>
    </message>
    <message>
        <source>&amp;About</source>
        <translation>&amp;O programu</translation>
    </message>
    <message>
        <source>The language changes at the next start of the workbench.</source>
        <translation>Jazyk se změní při příštím spuštění workbenche.</translation>
    </message>
    <message>
        <source>User guide</source>
        <translation>Uživatelská příručka</translation>
    </message>
    <message>
        <source>The user guide is %1</source>
        <translation>Uživatelská příručka je %1</translation>
    </message>
    <message>
        <source>The user guide (docs/user-guide.md) is not installed here.</source>
        <translation>Uživatelská příručka (docs/user-guide.md) zde není nainstalována.</translation>
    </message>
    <message>
        <source>Open a recording to replay it here.</source>
        <translation>Otevřete záznam a přehrajte ho zde.</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Jazyk</translation>
    </message>
    <message>
        <source>The language changes when the workbench starts. Restart it now?</source>
        <translation>Jazyk se změní při spuštění workbenche. Restartovat ho nyní?</translation>
    </message>
</context>
<context>
    <name>radar::workbench::Recording</name>
    <message>
        <source>A recording is already running; stop it first</source>
        <translation>Nahrávání už běží; nejprve ho zastavte</translation>
    </message>
    <message>
        <source>%1 exists already; recordings are never overwritten, choose another name</source>
        <translation>%1 už existuje; záznamy se nikdy nepřepisují, zvolte jiný název</translation>
    </message>
    <message>
        <source>Cannot record to %1: %2</source>
        <translation>Nelze nahrávat do %1: %2</translation>
    </message>
    <message>
        <source>Notes go into a recording; start recording first</source>
        <translation>Poznámky patří do záznamu; nejprve spusťte nahrávání</translation>
    </message>
</context>
<context>
    <name>radar::workbench::ReplayController</name>
    <message>
        <source>Cannot replay %1: %2</source>
        <translation>Nelze přehrát %1: %2</translation>
    </message>
    <message>
        <source>%1 holds no frames to replay</source>
        <translation>%1 neobsahuje žádné snímky k přehrání</translation>
    </message>
    <message>
        <source>Frame %1 refers to config_id %2, which the recording does not describe; skipped</source>
        <translation>Snímek %1 odkazuje na config_id %2, který záznam nepopisuje; přeskočen</translation>
    </message>
    <message>
        <source>frame %1 of %2</source>
        <translation>snímek %1 z %2</translation>
    </message>
    <message>
        <source>, paused</source>
        <translation>, pozastaveno</translation>
    </message>
    <message>
        <source>, at the end</source>
        <translation>, na konci</translation>
    </message>
</context>
<context>
    <name>radar::workbench::Session</name>
    <message>
        <source>replay of %1</source>
        <translation>přehrávání %1</translation>
    </message>
    <message>
        <source>built-in simulator</source>
        <translation>vestavěný simulátor</translation>
    </message>
    <message>
        <source>built-in simulator, scene %1</source>
        <translation>vestavěný simulátor, scéna %1</translation>
    </message>
    <message>
        <source>The built-in radar server did not start: %1</source>
        <translation>Vestavěný radarový server se nespustil: %1</translation>
    </message>
    <message>
        <source>radar server %1:%2</source>
        <translation>radarový server %1:%2</translation>
    </message>
    <message>
        <source>the connection ended before the radar answered</source>
        <translation>spojení skončilo dřív, než radar odpověděl</translation>
    </message>
    <message>
        <source>the radar runs it as config_id %1</source>
        <translation>radar s ní běží jako config_id %1</translation>
    </message>
    <message>
        <source>%1 (error %2, command %3)</source>
        <translation>%1 (chyba %2, příkaz %3)</translation>
    </message>
    <message>
        <source>done: %1</source>
        <translation>hotovo: %1</translation>
    </message>
    <message>
        <source>the radar runs config_id %1 but kept its own value of %2</source>
        <translation>radar běží s config_id %1, ale ponechal si vlastní hodnotu %2</translation>
    </message>
    <message>
        <source>the radar runs it as config_id %1; %2 apply to the workbench&apos;s own processing only (the server has no command for them)</source>
        <translation>radar s ní běží jako config_id %1; %2 platí jen pro vlastní zpracování ve workbenchi (server pro ně nemá příkaz)</translation>
    </message>
</context>
<context>
    <name>radar::workbench::StatusIndicators</name>
    <message>
        <source>Frames received per second / plot repaints per second</source>
        <translation>Přijaté snímky za sekundu / překreslení grafů za sekundu</translation>
    </message>
    <message>
        <source>Frames lost in transit (gaps in seq) since connecting</source>
        <translation>Snímky ztracené při přenosu (mezery v seq) od připojení</translation>
    </message>
    <message>
        <source>From the start of the acquisition to the plot showing it</source>
        <translation>Od začátku měření po jeho zobrazení v grafu</translation>
    </message>
    <message>
        <source>Configuration the newest frame was taken with</source>
        <translation>Konfigurace, se kterou byl pořízen nejnovější snímek</translation>
    </message>
    <message>
        <source>%1 frames/s, %2 paints/s</source>
        <translation>%1 snímků/s, %2 překreslení/s</translation>
    </message>
    <message>
        <source>dropped %1</source>
        <translation>ztraceno %1</translation>
    </message>
    <message>
        <source>latency -</source>
        <translation>zpoždění -</translation>
    </message>
    <message>
        <source>latency %1 ms</source>
        <translation>zpoždění %1 ms</translation>
    </message>
    <message>
        <source>config_id %1</source>
        <translation>config_id %1</translation>
    </message>
    <message>
        <source>REC %1 s</source>
        <translation>REC %1 s</translation>
    </message>
    <message>
        <source>not recording</source>
        <translation>nenahrává se</translation>
    </message>
</context>
<context>
    <name>radar::workbench::TokenPrompt</name>
    <message>
        <source>Server token</source>
        <translation>Token serveru</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Připojit</translation>
    </message>
    <message>
        <source>the token is empty</source>
        <translation>token je prázdný</translation>
    </message>
    <message>
        <source>The radar server %1:%2 asks for a token (%3).
Enter the first line of its token file:</source>
        <translation>Radarový server %1:%2 žádá token (%3).
Zadejte první řádek jeho souboru s tokenem:</translation>
    </message>
</context>
</TS>
