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
    <name>radar::widgets::MapLegend</name>
    <message>
        <source>Legend ▴</source>
        <translation>Legenda ▴</translation>
    </message>
    <message>
        <source>Legend ▾</source>
        <translation>Legenda ▾</translation>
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
        <translation>Signál MF</translation>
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
    <message>
        <source>Map</source>
        <translation>Mapa</translation>
    </message>
</context>
<context>
    <name>radar::workbench::MapDock</name>
    <message>
        <source>radar (thesis)</source>
        <translation>radar (diplomová práce)</translation>
    </message>
    <message>
        <source>log-odds (baseline)</source>
        <translation>log-odds (srovnávací)</translation>
    </message>
    <message>
        <source>focused</source>
        <translation>zaostřený</translation>
    </message>
    <message>
        <source>Start drive</source>
        <translation>Spustit jízdu</translation>
    </message>
    <message>
        <source>Drive the simulated scene's trajectory (SIMulation:DRIVe ON)</source>
        <translation>Projet trajektorii simulované scény (SIMulation:DRIVe ON)</translation>
    </message>
    <message>
        <source>Stop drive</source>
        <translation>Zastavit jízdu</translation>
    </message>
    <message>
        <source>Pause mapping</source>
        <translation>Pozastavit mapování</translation>
    </message>
    <message>
        <source>Frames that arrive while paused are not mapped</source>
        <translation>Snímky, které přijdou během pozastavení, se nemapují</translation>
    </message>
    <message>
        <source>Reset map</source>
        <translation>Vymazat mapu</translation>
    </message>
    <message>
        <source>Mapping algorithm; changing it re-maps the frames so far</source>
        <translation>Algoritmus mapování; jeho změna znovu zmapuje dosavadní snímky</translation>
    </message>
    <message>
        <source>Parameters…</source>
        <translation>Parametry…</translation>
    </message>
    <message>
        <source>Re-map</source>
        <translation>Přemapovat</translation>
    </message>
    <message>
        <source>Map the frames so far again with the current algorithm and parameters</source>
        <translation>Znovu zmapovat dosavadní snímky s aktuálním algoritmem a parametry</translation>
    </message>
    <message>
        <source>Pose: fresh</source>
        <translation>Poloha: čerstvá</translation>
    </message>
    <message>
        <source>Pose: stale (no new pose for %1 s)</source>
        <translation>Poloha: zastaralá (žádná nová poloha %1 s)</translation>
    </message>
    <message>
        <source>Pose: unknown (the frames carry no usable pose)</source>
        <translation>Poloha: neznámá (snímky nenesou použitelnou polohu)</translation>
    </message>
    <message>
        <source>%1 frames mapped, %2 without a usable pose (not mapped)</source>
        <translation>zmapováno snímků: %1, bez použitelné polohy (nemapováno): %2</translation>
    </message>
    <message>
        <source>, %1 refused</source>
        <translation>, odmítnuto: %1</translation>
    </message>
    <message>
        <source>, %1 while paused</source>
        <translation>, během pozastavení: %1</translation>
    </message>
    <message>
        <source>, %1 waiting</source>
        <translation>, čeká: %1</translation>
    </message>
    <message>
        <source>x %1 m, y %2 m, heading %3°, sweeper %4°, pan %5°</source>
        <translation>x %1 m, y %2 m, azimut %3°, rozmítač %4°, otočení %5°</translation>
    </message>
    <message>
        <source>Re-mapping %1 of %2 frames</source>
        <translation>Přemapováno %1 z %2 snímků</translation>
    </message>
</context>
<context>
    <name>radar::workbench::MapFeeder</name>
    <message>
        <source>no map to export: no frame with a usable pose was mapped</source>
        <translation>není co exportovat: nebyl zmapován žádný snímek s použitelnou polohou</translation>
    </message>
</context>
<context>
    <name>radar::workbench::MapParamsDialog</name>
    <message>
        <source>Mapping parameters</source>
        <translation>Parametry mapování</translation>
    </message>
    <message>
        <source>The mapping engine's parameters (docs/mapping.md). Defaults are the thesis' values; the range limits follow the radar's configuration unless given here.</source>
        <translation>Parametry mapovacího jádra (docs/mapping.md). Výchozí jsou hodnoty z diplomové práce; meze vzdálenosti se řídí konfigurací radaru, pokud je zde nezadáte.</translation>
    </message>
    <message>
        <source>Not accepted: %1</source>
        <translation>Nepřijato: %1</translation>
    </message>
</context>
<context>
    <name>radar::workbench::RangeCalibrationControl</name>
    <message>
        <source>The range calibration of the last session is not applied: %1</source>
        <translation>Kalibrace vzdálenosti z minulého sezení se nepoužije: %1</translation>
    </message>
    <message>
        <source>Load range &amp;calibration...</source>
        <translation>Načíst &amp;kalibraci vzdálenosti...</translation>
    </message>
    <message>
        <source>C&amp;lear range calibration</source>
        <translation>&amp;Zrušit kalibraci vzdálenosti</translation>
    </message>
    <message>
        <source>Range calibration: scale %1, offset %2 m</source>
        <translation>Kalibrace vzdálenosti: měřítko %1, posun %2 m</translation>
    </message>
    <message>
        <source> (measured with another configuration: %1)</source>
        <translation> (změřena s jinou konfigurací: %1)</translation>
    </message>
    <message>
        <source>Target ranges are corrected with %1 (%2, measured %3 on %4); spectra stay raw.</source>
        <translation>Vzdálenosti cílů se opravují podle %1 (%2, změřeno %3 na %4); spektra zůstávají nezměněná.</translation>
    </message>
    <message>
        <source>Load range calibration</source>
        <translation>Načíst kalibraci vzdálenosti</translation>
    </message>
    <message>
        <source>Range calibration (*.json)</source>
        <translation>Kalibrace vzdálenosti (*.json)</translation>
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
    <name>radar::workbench::ReplayPanel</name>
    <message>
        <source>&lt;b&gt;Replaying a recording&lt;/b&gt; (no radar connected)</source>
        <translation>&lt;b&gt;Přehrává se záznam&lt;/b&gt; (žádný radar není připojen)</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Soubor</translation>
    </message>
    <message>
        <source>Recorded from</source>
        <translation>Zaznamenáno z</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Zdroj</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Pozice</translation>
    </message>
    <message>
        <source>(the recording does not say)</source>
        <translation>(záznam to neuvádí)</translation>
    </message>
    <message>
        <source>(not recorded)</source>
        <translation>(nezaznamenáno)</translation>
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
    <message>
        <source>Simulated drive started</source>
        <translation>Simulovaná jízda spuštěna</translation>
    </message>
    <message>
        <source>Simulated drive stopped</source>
        <translation>Simulovaná jízda zastavena</translation>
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
<context>
    <name>radar::client::QtInstrument</name>
    <message>
        <source>the radar client is gone</source>
        <translation>klient radaru zanikl</translation>
    </message>
    <message>
        <source>declined in the wizard (%1)</source>
        <translation>odmítnuto v průvodci (%1)</translation>
    </message>
    <message>
        <source>recording stopped: %1</source>
        <translation>záznam se zastavil: %1</translation>
    </message>
</context>
<context>
    <name>radar::client::RadarDevices</name>
    <message>
        <source>no answer within %1 s</source>
        <translation>žádná odpověď do %1 s</translation>
    </message>
    <message>
        <source>%1: no client</source>
        <translation>%1: chybí klient</translation>
    </message>
    <message>
        <source>%1: %2,&quot;%3&quot;</source>
        <translation>%1: %2,&quot;%3&quot;</translation>
    </message>
    <message>
        <source>%1: *OPC? answered &quot;%2&quot;</source>
        <translation>%1: *OPC? odpověděl &quot;%2&quot;</translation>
    </message>
    <message>
        <source>the pan-tilt unit's move to pan %1 deg, tilt %2 deg</source>
        <translation>pohyb otočné hlavice na pan %1°, tilt %2°</translation>
    </message>
    <message>
        <source>%1 could not be checked on a frame: %2</source>
        <translation>%1 nelze ověřit na snímku: %2</translation>
    </message>
    <message>
        <source>the pan-tilt unit reported pan %1 deg, tilt %2 deg on frame %3, %4 s after it was told to move to pan %5 deg, tilt %6 deg</source>
        <translation>otočná hlavice hlásila pan %1°, tilt %2° na snímku %3, %4 s poté, co měla přejet na pan %5°, tilt %6°</translation>
    </message>
    <message>
        <source>the linear stage's move to %1 m</source>
        <translation>pohyb lineárního posuvu na %1 m</translation>
    </message>
    <message>
        <source>the simulator's sample %1</source>
        <translation>vzorek simulátoru %1</translation>
    </message>
    <message>
        <source>the simulator's sensor placement (%1)</source>
        <translation>umístění senzoru v simulátoru (%1)</translation>
    </message>
    <message>
        <source>SIM:SENS? answered &quot;%1&quot;, not four numbers x,y,z,heading</source>
        <translation>SIM:SENS? odpověděl &quot;%1&quot;, ne čtyři čísla x,y,z,azimut</translation>
    </message>
    <message>
        <source>loading the simulator's scene</source>
        <translation>načtení scény simulátoru</translation>
    </message>
    <message>
        <source>a frame could not be read: %1</source>
        <translation>snímek nelze přečíst: %1</translation>
    </message>
    <message>
        <source>collect needs a frame count of at least 1, got %1</source>
        <translation>sběr potřebuje alespoň 1 snímek, zadáno %1</translation>
    </message>
    <message>
        <source>collecting %1 frames</source>
        <translation>sběr %1 snímků</translation>
    </message>
</context>
<context>
    <name>radar::wizards</name>
    <message>
        <source>Transmittance</source>
        <translation>Propustnost</translation>
    </message>
    <message>
        <source>Reflectivity</source>
        <translation>Odrazivost</translation>
    </message>
    <message>
        <source>Samples measured</source>
        <translation>Změřené vzorky</translation>
    </message>
    <message>
        <source>cannot write the PDF %1</source>
        <translation>PDF %1 nelze zapsat</translation>
    </message>
    <message>
        <source>Date: %1</source>
        <translation>Datum: %1</translation>
    </message>
    <message>
        <source>Server: %1</source>
        <translation>Server: %1</translation>
    </message>
    <message>
        <source>Recording: %1</source>
        <translation>Záznam: %1</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Výsledky</translation>
    </message>
    <message>
        <source>Configuration (CONFigure:ALL?)</source>
        <translation>Konfigurace (CONFigure:ALL?)</translation>
    </message>
    <message>
        <source>%1 deg</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 ± %2 deg</source>
        <translation>%1 ± %2°</translation>
    </message>
    <message>
        <source>%1 deg: %2 dB</source>
        <translation>%1°: %2 dB</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>Údaj</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <source>not determined</source>
        <translation>neurčeno</translation>
    </message>
    <message>
        <source>not scanned</source>
        <translation>neměřeno</translation>
    </message>
    <message>
        <source>: half-power width</source>
        <translation>: šířka v polovině výkonu</translation>
    </message>
    <message>
        <source>: peak at</source>
        <translation>: poloha maxima</translation>
    </message>
    <message>
        <source>: Gaussian fit width</source>
        <translation>: šířka Gaussova fitu</translation>
    </message>
    <message>
        <source>: sidelobes</source>
        <translation>: postranní laloky</translation>
    </message>
    <message>
        <source>none</source>
        <translation>žádné</translation>
    </message>
    <message>
        <source>mean %1 cm, std %2 cm, RMS %3 cm over %4 frames</source>
        <translation>průměr %1 cm, sm. odch. %2 cm, RMS %3 cm z %4 snímků</translation>
    </message>
    <message>
        <source>Reflector range</source>
        <translation>Vzdálenost odražeče</translation>
    </message>
    <message>
        <source>Nodes measured</source>
        <translation>Změřené uzly</translation>
    </message>
    <message>
        <source>Horizontal</source>
        <translation>Vodorovný</translation>
    </message>
    <message>
        <source>Vertical</source>
        <translation>Svislý</translation>
    </message>
    <message>
        <source>Steps measured</source>
        <translation>Změřené kroky</translation>
    </message>
    <message>
        <source>Valid band from</source>
        <translation>Platné pásmo od</translation>
    </message>
    <message>
        <source>Error, maximum bin (thesis)</source>
        <translation>Chyba, maximální bin (práce)</translation>
    </message>
    <message>
        <source>Error, refined</source>
        <translation>Chyba, zpřesněná</translation>
    </message>
    <message>
        <source>Calibration fit (refined)</source>
        <translation>Kalibrační fit (zpřesněný)</translation>
    </message>
    <message>
        <source>measured = %1 × true %2 %3 m (±%4, ±%5 m)</source>
        <translation>změřená = %1 × skutečná %2 %3 m (±%4, ±%5 m)</translation>
    </message>
    <message>
        <source>Reference (air)</source>
        <translation>Reference (vzduch)</translation>
    </message>
    <message>
        <source>Sample / reflector at</source>
        <translation>Vzorek / odražeč v</translation>
    </message>
    <message>
        <source>transmittance %1 dB, reflectivity %2 dB</source>
        <translation>propustnost %1 dB, odrazivost %2 dB</translation>
    </message>
    <message>
        <source>Material</source>
        <translation>Materiál</translation>
    </message>
    <message>
        <source>Distance to the spot</source>
        <translation>Vzdálenost k bodu</translation>
    </message>
    <message>
        <source>Angles measured</source>
        <translation>Změřené úhly</translation>
    </message>
    <message>
        <source>Visibility angle (-3 dB, full)</source>
        <translation>Úhel viditelnosti (-3 dB, celý)</translation>
    </message>
    <message>
        <source>Diffuse floor</source>
        <translation>Difúzní úroveň</translation>
    </message>
</context>
<context>
    <name>radar::wizards::CharacterizeWizard</name>
    <message>
        <source>&lt; &amp;Back</source>
        <translation>&lt; &amp;Zpět</translation>
    </message>
    <message>
        <source>&amp;Next &gt;</source>
        <translation>&amp;Další &gt;</translation>
    </message>
    <message>
        <source>&amp;Finish</source>
        <translation>&amp;Dokončit</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Zrušit</translation>
    </message>
    <message>
        <source>Characterize: %1</source>
        <translation>Charakterizace: %1</translation>
    </message>
</context>
<context>
    <name>radar::wizards::CheckModel</name>
    <message>
        <source>Connected to the radar server</source>
        <translation>Připojeno k serveru radaru</translation>
    </message>
    <message>
        <source>not connected: %1</source>
        <translation>nepřipojeno: %1</translation>
    </message>
    <message>
        <source>no server</source>
        <translation>žádný server</translation>
    </message>
    <message>
        <source>Exclusive control (lock) held</source>
        <translation>Výhradní řízení (zámek) drženo</translation>
    </message>
    <message>
        <source>asking the server</source>
        <translation>dotaz na server</translation>
    </message>
    <message>
        <source>needs the connection</source>
        <translation>potřebuje spojení</translation>
    </message>
    <message>
        <source>this workbench holds the lock</source>
        <translation>zámek drží tento workbench</translation>
    </message>
    <message>
        <source>another connection holds the lock; close it or wait until it lets go, then check again</source>
        <translation>zámek drží jiné spojení; zavřete ho nebo počkejte, až ho uvolní, a zkontrolujte znovu</translation>
    </message>
    <message>
        <source>Devices present</source>
        <translation>Zařízení k dispozici</translation>
    </message>
    <message>
        <source>pan-tilt unit found (PTU:PAN, PTU:TILT)</source>
        <translation>otočná hlavice nalezena (PTU:PAN, PTU:TILT)</translation>
    </message>
    <message>
        <source>no pan-tilt unit (PTU:PAN answers -241): you turn the sensor by hand at every node</source>
        <translation>chybí otočná hlavice (PTU:PAN odpovídá -241): senzor natočíte v každém uzlu ručně</translation>
    </message>
    <message>
        <source>linear stage found (STAGe:POSition)</source>
        <translation>lineární posuv nalezen (STAGe:POSition)</translation>
    </message>
    <message>
        <source>no linear stage; the simulator moves the sensor (SIMulation:SENSor)</source>
        <translation>bez lineárního posuvu; senzor posouvá simulátor (SIMulation:SENSor)</translation>
    </message>
    <message>
        <source>no linear stage (STAGe:POSition answers -241): you move the sensor by hand at every step</source>
        <translation>chybí lineární posuv (STAGe:POSition odpovídá -241): senzor posunete v každém kroku ručně</translation>
    </message>
    <message>
        <source>the simulator places the samples (SIMulation:SAMPle)</source>
        <translation>vzorky vkládá simulátor (SIMulation:SAMPle)</translation>
    </message>
    <message>
        <source>you put each sample across the beam by hand</source>
        <translation>každý vzorek vložíte do svazku ručně</translation>
    </message>
    <message>
        <source>the simulator places the sensor around the spot (SIMulation:SENSor)</source>
        <translation>senzor kolem bodu rozmisťuje simulátor (SIMulation:SENSor)</translation>
    </message>
    <message>
        <source>you place the sensor at every angle by hand</source>
        <translation>senzor pro každý úhel umístíte ručně</translation>
    </message>
    <message>
        <source>Surface seen</source>
        <translation>Povrch viditelný</translation>
    </message>
    <message>
        <source>Target found</source>
        <translation>Cíl nalezen</translation>
    </message>
    <message>
        <source>measuring</source>
        <translation>měří se</translation>
    </message>
    <message>
        <source>no echo stands %1 dB above the noise in the band (strongest %2 dB at %3 m); aim the sensor at the target</source>
        <translation>žádná odezva v pásmu není %1 dB nad šumem (nejsilnější %2 dB v %3 m); namiřte senzor na cíl</translation>
    </message>
    <message>
        <source>strongest echo at %1 m, %2 dB above the noise</source>
        <translation>nejsilnější odezva v %1 m, %2 dB nad šumem</translation>
    </message>
</context>
<context>
    <name>radar::wizards::CheckPage</name>
    <message>
        <source>Check</source>
        <translation>Kontrola</translation>
    </message>
    <message>
        <source>Everything the run needs, and what to do when something is missing</source>
        <translation>Vše, co měření potřebuje, a co dělat, když něco chybí</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Výsledek</translation>
    </message>
    <message>
        <source>Check again</source>
        <translation>Zkontrolovat znovu</translation>
    </message>
    <message>
        <source>SYST:LOCK:REQ? failed: %1,&quot;%2&quot;</source>
        <translation>SYST:LOCK:REQ? selhal: %1,&quot;%2&quot;</translation>
    </message>
</context>
<context>
    <name>radar::wizards::IntroPage</name>
    <message>
        <source>&lt;p&gt;Measures the antenna's beam pattern (thesis 6.1.1): the pan-tilt unit turns the sensor node by node while it looks at a corner reflector, and each node's level is averaged over its frames.&lt;/p&gt;&lt;p&gt;&lt;b&gt;You need&lt;/b&gt; the sensor on a pan-tilt unit and a corner reflector 2-6 m ahead at the sensor's height, with nothing else strong in the beam. Point the sensor at the reflector before you start: the check finds the reflector's range by itself.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Results:&lt;/b&gt; the pan x tilt map, the horizontal and vertical cross-sections (polar), the half-power widths and the sidelobes.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Měří vyzařovací diagram antény (práce 6.1.1): otočná hlavice natáčí senzor uzel po uzlu, zatímco míří na koutový odražeč, a úroveň v každém uzlu se průměruje přes jeho snímky.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Potřebujete&lt;/b&gt; senzor na otočné hlavici a koutový odražeč 2–6 m před ním ve stejné výšce, bez jiných silných odrazů ve svazku. Před startem senzor namiřte na odražeč: kontrola najde jeho vzdálenost sama.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Výsledky:&lt;/b&gt; mapa pan x tilt, vodorovný a svislý řez (polárně), šířky v polovině výkonu a postranní laloky.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Measures range accuracy (thesis 6.1.2): the sensor moves along its boresight towards a fixed target, and at each true range the frames are measured with the thesis' maximum-bin estimator and the refined one.&lt;/p&gt;&lt;p&gt;&lt;b&gt;You need&lt;/b&gt; a corner reflector straight ahead and the distance from the sensor's start to it, measured with a tape. A linear stage moves the sensor where its travel allows; otherwise you move it by hand at each step.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Results:&lt;/b&gt; the response image, estimated against true range, the error histogram, mean, std and RMS error and the calibration fit.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Měří přesnost vzdálenosti (práce 6.1.2): senzor se posouvá podél své osy k pevnému cíli a v každé skutečné vzdálenosti se snímky vyhodnotí odhadem podle maximálního binu z práce i zpřesněným odhadem.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Potřebujete&lt;/b&gt; koutový odražeč přímo před senzorem a vzdálenost od výchozí polohy senzoru k němu, změřenou pásmem. Kde to dovolí jeho zdvih, posouvá senzor lineární posuv; jinak ho v každém kroku posunete ručně.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Výsledky:&lt;/b&gt; obraz odezvy, odhad proti skutečné vzdálenosti, histogram chyb, průměrná, směrodatná a RMS chyba a kalibrační fit.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Measures materials (thesis 6.2.1): first the reflector alone (air), then each sample put across the beam between the sensor and the reflector.&lt;/p&gt;&lt;p&gt;&lt;b&gt;You need&lt;/b&gt; a corner reflector 5 m ahead and the samples, each large enough to cover the beam at 3 m.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Results:&lt;/b&gt; transmittance and reflectivity of each sample (thesis Table 6.1) and the mean spectra overlaid.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Měří materiály (práce 6.2.1): nejprve samotný odražeč (vzduch), pak každý vzorek vložený napříč svazkem mezi senzor a odražeč.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Potřebujete&lt;/b&gt; koutový odražeč 5 m před senzorem a vzorky, každý dost velký, aby ve 3 m zakryl svazek.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Výsledky:&lt;/b&gt; propustnost a odrazivost každého vzorku (tabulka 6.1 práce) a překrytá průměrná spektra.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Measures how visible a flat surface is from oblique angles (thesis 6.2.2): the sensor stays aimed at one spot of the surface and is placed at each angle around it, always at the same distance.&lt;/p&gt;&lt;p&gt;&lt;b&gt;You need&lt;/b&gt; a flat wall or board of the material, and room to place the sensor on a circle around the spot.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Results:&lt;/b&gt; level against angle, the full -3 dB visibility angle and the diffuse floor.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Měří, jak je rovný povrch vidět pod šikmými úhly (práce 6.2.2): senzor zůstává namířený na jeden bod povrchu a pro každý úhel se umístí kolem něj, vždy ve stejné vzdálenosti.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Potřebujete&lt;/b&gt; rovnou stěnu nebo desku z daného materiálu a místo pro senzor na kružnici kolem bodu.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Výsledky:&lt;/b&gt; úroveň v závislosti na úhlu, celý úhel viditelnosti při -3 dB a difúzní úroveň.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>What you need and how to set it up</source>
        <translation>Co potřebujete a jak to sestavit</translation>
    </message>
    <message>
        <source>Built-in simulator: load the scene &quot;%1&quot; for this procedure and let the simulator do the hand steps (SIMulation:SAMPle, SIMulation:SENSor)</source>
        <translation>Vestavěný simulátor: načíst pro tuto proceduru scénu &quot;%1&quot; a ruční kroky nechat na simulátoru (SIMulation:SAMPle, SIMulation:SENSor)</translation>
    </message>
</context>
<context>
    <name>radar::wizards::Menu</name>
    <message>
        <source>&amp;Characterize</source>
        <translation>&amp;Charakterizace</translation>
    </message>
    <message>
        <source>&amp;Beam pattern...</source>
        <translation>&amp;Vyzařovací diagram...</translation>
    </message>
    <message>
        <source>&amp;Range accuracy...</source>
        <translation>&amp;Přesnost vzdálenosti...</translation>
    </message>
    <message>
        <source>&amp;Materials...</source>
        <translation>&amp;Materiály...</translation>
    </message>
    <message>
        <source>&amp;Visibility...</source>
        <translation>Vi&amp;ditelnost...</translation>
    </message>
</context>
<context>
    <name>radar::wizards::ParametersModel</name>
    <message>
        <source>FROM:TO:STEP or one value</source>
        <translation>OD:DO:KROK nebo jedna hodnota</translation>
    </message>
    <message>
        <source>1 to 10000 frames</source>
        <translation>1 až 10000 snímků</translation>
    </message>
    <message>
        <source>Pan angles (deg)</source>
        <translation>Úhly pan (°)</translation>
    </message>
    <message>
        <source>Tilt angles (deg)</source>
        <translation>Úhly tilt (°)</translation>
    </message>
    <message>
        <source>Frames per node</source>
        <translation>Snímků na uzel</translation>
    </message>
    <message>
        <source>Target distance (m)</source>
        <translation>Vzdálenost cíle (m)</translation>
    </message>
    <message>
        <source>measured from the sensor's start along boresight</source>
        <translation>měřeno od výchozí polohy senzoru podél osy</translation>
    </message>
    <message>
        <source>True range from (m)</source>
        <translation>Skutečná vzdálenost od (m)</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>metry</translation>
    </message>
    <message>
        <source>True range to (m)</source>
        <translation>Skutečná vzdálenost do (m)</translation>
    </message>
    <message>
        <source>Step (m)</source>
        <translation>Krok (m)</translation>
    </message>
    <message>
        <source>Frames per step</source>
        <translation>Snímků na krok</translation>
    </message>
    <message>
        <source>Detector</source>
        <translation>Detektor</translation>
    </message>
    <message>
        <source>max, threshold or cfar</source>
        <translation>max, threshold nebo cfar</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Vzorky</translation>
    </message>
    <message>
        <source>names separated by commas</source>
        <translation>názvy oddělené čárkami</translation>
    </message>
    <message>
        <source>Frames per sample</source>
        <translation>Snímků na vzorek</translation>
    </message>
    <message>
        <source>Surface material</source>
        <translation>Materiál povrchu</translation>
    </message>
    <message>
        <source>for the report</source>
        <translation>pro protokol</translation>
    </message>
    <message>
        <source>Angles (deg)</source>
        <translation>Úhly (°)</translation>
    </message>
    <message>
        <source>Distance to the spot (m)</source>
        <translation>Vzdálenost k bodu (m)</translation>
    </message>
    <message>
        <source>Frames per angle</source>
        <translation>Snímků na úhel</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not an option of %2 followed by a value; use %3</source>
        <translation>&quot;%1&quot; není volba procedury %2 následovaná hodnotou; použijte %3</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be a number, not &quot;%2&quot;</source>
        <translation>&quot;%1&quot; musí být číslo, ne &quot;%2&quot;</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be a whole number of frames, not &quot;%2&quot;</source>
        <translation>&quot;%1&quot; musí být celý počet snímků, ne &quot;%2&quot;</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is needed: measure the distance from the sensor to the target along boresight</source>
        <translation>&quot;%1&quot; je nutná: změřte vzdálenost od senzoru k cíli podél osy</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be max, threshold or cfar, not &quot;%2&quot;</source>
        <translation>&quot;%1&quot; musí být max, threshold nebo cfar, ne &quot;%2&quot;</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>neznámá</translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
</context>
<context>
    <name>radar::wizards::ParametersPage</name>
    <message>
        <source>Parameters</source>
        <translation>Parametry</translation>
    </message>
    <message>
        <source>The defaults are those of radar-characterize; the run's time follows from them</source>
        <translation>Výchozí hodnoty jsou stejné jako u radar-characterize; z nich plyne doba měření</translation>
    </message>
    <message>
        <source>The simulator's scene puts the target %1 m ahead of the sensor.</source>
        <translation>Scéna simulátoru má cíl %1 m před senzorem.</translation>
    </message>
    <message>
        <source>The check saw the strongest echo at %1 m; type the distance you measured with the tape.</source>
        <translation>Kontrola viděla nejsilnější odezvu v %1 m; zadejte vzdálenost změřenou pásmem.</translation>
    </message>
    <message>
        <source>Steps: %1. The run takes about %2.</source>
        <translation>Kroků: %1. Měření potrvá asi %2.</translation>
    </message>
</context>
<context>
    <name>radar::wizards::Procedure</name>
    <message>
        <source>Beam pattern</source>
        <translation>Vyzařovací diagram</translation>
    </message>
    <message>
        <source>Range accuracy</source>
        <translation>Přesnost vzdálenosti</translation>
    </message>
    <message>
        <source>Materials</source>
        <translation>Materiály</translation>
    </message>
    <message>
        <source>Visibility</source>
        <translation>Viditelnost</translation>
    </message>
</context>
<context>
    <name>radar::wizards::ResultsPage</name>
    <message>
        <source>Results</source>
        <translation>Výsledky</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>Údaj</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <source>Save PDF report...</source>
        <translation>Uložit protokol PDF...</translation>
    </message>
    <message>
        <source>Save JSON...</source>
        <translation>Uložit JSON...</translation>
    </message>
    <message>
        <source>Save CSV...</source>
        <translation>Uložit CSV...</translation>
    </message>
    <message>
        <source>Save calibration...</source>
        <translation>Uložit kalibraci...</translation>
    </message>
    <message>
        <source>The fit measured = scale * true + offset as a range calibration file, for Characterize &gt; Load range calibration... and radar-map --range-calibration</source>
        <translation>Proložení naměřená = měřítko * skutečná + posun jako soubor kalibrace vzdálenosti, pro Charakterizace &gt; Načíst kalibraci vzdálenosti... a radar-map --range-calibration</translation>
    </message>
    <message>
        <source>Range calibration (*.json)</source>
        <translation>Kalibrace vzdálenosti (*.json)</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Beam map (pan x tilt)</source>
        <translation>Mapa svazku (pan x tilt)</translation>
    </message>
    <message>
        <source>Cross-sections through the maximum</source>
        <translation>Řezy maximem</translation>
    </message>
    <message>
        <source>Horizontal cross-section (polar)</source>
        <translation>Vodorovný řez (polární)</translation>
    </message>
    <message>
        <source>Horizontal</source>
        <translation>Vodorovný</translation>
    </message>
    <message>
        <source>Vertical cross-section (polar)</source>
        <translation>Svislý řez (polární)</translation>
    </message>
    <message>
        <source>Vertical</source>
        <translation>Svislý</translation>
    </message>
    <message>
        <source>Response image</source>
        <translation>Obraz odezvy</translation>
    </message>
    <message>
        <source>Estimated against true range</source>
        <translation>Odhad proti skutečné vzdálenosti</translation>
    </message>
    <message>
        <source>Error histogram</source>
        <translation>Histogram chyb</translation>
    </message>
    <message>
        <source>Transmittance and reflectivity</source>
        <translation>Propustnost a odrazivost</translation>
    </message>
    <message>
        <source>Mean spectra</source>
        <translation>Průměrná spektra</translation>
    </message>
    <message>
        <source>Level against angle</source>
        <translation>Úroveň v závislosti na úhlu</translation>
    </message>
    <message>
        <source>The run stopped: %1. The steps measured before are shown.</source>
        <translation>Měření se zastavilo: %1. Zobrazeny jsou dříve změřené kroky.</translation>
    </message>
    <message>
        <source>The run was aborted; the %1 steps measured before are shown.</source>
        <translation>Měření bylo přerušeno; zobrazeno je %1 dříve změřených kroků.</translation>
    </message>
    <message>
        <source>%1: all %2 steps measured.</source>
        <translation>%1: změřeny všechny kroky (%2).</translation>
    </message>
    <message>
        <source>Recording: %1</source>
        <translation>Záznam: %1</translation>
    </message>
    <message>
        <source>%1 - characterization report</source>
        <translation>%1 – protokol charakterizace</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>%1 nelze zapsat: %2</translation>
    </message>
    <message>
        <source>nothing was measured</source>
        <translation>nic nebylo změřeno</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Uložit</translation>
    </message>
</context>
<context>
    <name>radar::wizards::RunControlsModel</name>
    <message>
        <source>Not started</source>
        <translation>Nespuštěno</translation>
    </message>
    <message>
        <source>Checking the instrument</source>
        <translation>Kontrola přístroje</translation>
    </message>
    <message>
        <source>Moving</source>
        <translation>Pohyb</translation>
    </message>
    <message>
        <source>Collecting frames</source>
        <translation>Sběr snímků</translation>
    </message>
    <message>
        <source>Analysing</source>
        <translation>Analýza</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pozastaveno</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Hotovo</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>Selhalo</translation>
    </message>
    <message>
        <source>Aborted</source>
        <translation>Přerušeno</translation>
    </message>
</context>
<context>
    <name>radar::wizards::RunPage</name>
    <message>
        <source>Run</source>
        <translation>Měření</translation>
    </message>
    <message>
        <source>The measurement; every frame goes into the run's recording</source>
        <translation>Měření; každý snímek jde do záznamu běhu</translation>
    </message>
    <message>
        <source>Hand step</source>
        <translation>Ruční krok</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Hotovo</translation>
    </message>
    <message>
        <source>Stop here</source>
        <translation>Zde skončit</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pozastavit</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Pokračovat</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Přerušit</translation>
    </message>
    <message>
        <source>Cannot create the run's recording %1: %2</source>
        <translation>Záznam běhu %1 nelze vytvořit: %2</translation>
    </message>
    <message>
        <source>Step %1 of %2: %3</source>
        <translation>Krok %1 z %2: %3</translation>
    </message>
    <message>
        <source>Stopped: %1</source>
        <translation>Zastaveno: %1</translation>
    </message>
    <message>
        <source>%1 - %2 of %3 steps, %4 left</source>
        <translation>%1 – %2 z %3 kroků, zbývá %4</translation>
    </message>
</context>
<context>
    <name>radar::wizards::SetupDiagram</name>
    <message>
        <source>pan / tilt</source>
        <translation>pan / tilt</translation>
    </message>
    <message>
        <source>sensor on the pan-tilt unit</source>
        <translation>senzor na otočné hlavici</translation>
    </message>
    <message>
        <source>corner reflector</source>
        <translation>koutový odražeč</translation>
    </message>
    <message>
        <source>2-6 m, same height, free space around</source>
        <translation>2–6 m, stejná výška, volný prostor kolem</translation>
    </message>
    <message>
        <source>sensor on the stage (start)</source>
        <translation>senzor na posuvu (start)</translation>
    </message>
    <message>
        <source>moved along boresight</source>
        <translation>posunut podél osy</translation>
    </message>
    <message>
        <source>target</source>
        <translation>cíl</translation>
    </message>
    <message>
        <source>target distance (tape measure)</source>
        <translation>vzdálenost cíle (pásmo)</translation>
    </message>
    <message>
        <source>sensor</source>
        <translation>senzor</translation>
    </message>
    <message>
        <source>sample across the beam</source>
        <translation>vzorek napříč svazkem</translation>
    </message>
    <message>
        <source>3 m</source>
        <translation>3 m</translation>
    </message>
    <message>
        <source>2 m</source>
        <translation>2 m</translation>
    </message>
    <message>
        <source>sensor, aimed at the spot</source>
        <translation>senzor, namířený na bod</translation>
    </message>
    <message>
        <source>flat surface</source>
        <translation>rovný povrch</translation>
    </message>
    <message>
        <source>same distance at every angle</source>
        <translation>stejná vzdálenost pro každý úhel</translation>
    </message>
</context>
<context>
    <name>radar::wizards::charts</name>
    <message>
        <source>Transmittance and reflectivity</source>
        <translation>Propustnost a odrazivost</translation>
    </message>
    <message>
        <source>transmittance (dB)</source>
        <translation>propustnost (dB)</translation>
    </message>
    <message>
        <source>reflectivity (dB)</source>
        <translation>odrazivost (dB)</translation>
    </message>
    <message>
        <source>dB</source>
        <translation>dB</translation>
    </message>
</context>
<context>
    <name>radar::wizards::plots</name>
    <message>
        <source>level (dB re max)</source>
        <translation>úroveň (dB vůči max.)</translation>
    </message>
    <message>
        <source>pan (deg)</source>
        <translation>pan (°)</translation>
    </message>
    <message>
        <source>tilt (deg)</source>
        <translation>tilt (°)</translation>
    </message>
    <message>
        <source>horizontal (pan)</source>
        <translation>vodorovně (pan)</translation>
    </message>
    <message>
        <source>vertical (tilt)</source>
        <translation>svisle (tilt)</translation>
    </message>
    <message>
        <source>angle (deg)</source>
        <translation>úhel (°)</translation>
    </message>
    <message>
        <source>level (dBFS)</source>
        <translation>úroveň (dBFS)</translation>
    </message>
    <message>
        <source>range bin (m)</source>
        <translation>bin vzdálenosti (m)</translation>
    </message>
    <message>
        <source>true range (m)</source>
        <translation>skutečná vzdálenost (m)</translation>
    </message>
    <message>
        <source>maximum bin (thesis)</source>
        <translation>maximální bin (práce)</translation>
    </message>
    <message>
        <source>refined</source>
        <translation>zpřesněný</translation>
    </message>
    <message>
        <source>estimated range (m)</source>
        <translation>odhadnutá vzdálenost (m)</translation>
    </message>
    <message>
        <source>error (cm)</source>
        <translation>chyba (cm)</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>snímky</translation>
    </message>
    <message>
        <source>range (m)</source>
        <translation>vzdálenost (m)</translation>
    </message>
    <message>
        <source>level</source>
        <translation>úroveň</translation>
    </message>
    <message>
        <source>incidence angle (deg)</source>
        <translation>úhel dopadu (°)</translation>
    </message>
</context>
</TS>
