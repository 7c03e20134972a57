<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6" generator="gen_osm_motorway.py">
  <node id="1000" lat="48.09992865" lon="11.50000008" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1001" lat="48.09992795" lon="11.50038414" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1002" lat="48.09992815" lon="11.50077020" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1003" lat="48.09992856" lon="11.50122625" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1004" lat="48.09992794" lon="11.50156911" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1005" lat="48.09992807" lon="11.50202060" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1006" lat="48.09992800" lon="11.50240666" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1007" lat="48.09992767" lon="11.50277812" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1008" lat="48.09992757" lon="11.50322992" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1009" lat="48.09992842" lon="11.50358151" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1010" lat="48.09992852" lon="11.50402896" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1011" lat="48.09992820" lon="11.50439282" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1012" lat="48.09992863" lon="11.50479925" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1013" lat="48.09993644" lon="11.50524239" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1014" lat="48.09995593" lon="11.50569290" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1015" lat="48.09997795" lon="11.50602233" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1016" lat="48.10001425" lon="11.50643767" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1017" lat="48.10006432" lon="11.50688084" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1018" lat="48.10012538" lon="11.50731380" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1019" lat="48.10018363" lon="11.50767000" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1020" lat="48.10025218" lon="11.50804474" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1021" lat="48.10034926" lon="11.50849054" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1022" lat="48.10041812" lon="11.50878000" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1023" lat="48.10054033" lon="11.50923995" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1024" lat="48.10056517" lon="11.50932950" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1025" lat="48.10063296" lon="11.50955822" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1026" lat="48.10074537" lon="11.50990951" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1027" lat="48.10086997" lon="11.51026853" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1028" lat="48.10100992" lon="11.51063872" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1029" lat="48.10116260" lon="11.51103801" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1030" lat="48.10127547" lon="11.51132754" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1031" lat="48.10142486" lon="11.51171499" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1032" lat="48.10156084" lon="11.51206808" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1033" lat="48.10168645" lon="11.51239363" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1034" lat="48.10182601" lon="11.51276041" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1035" lat="48.10194388" lon="11.51306468" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1036" lat="48.10207850" lon="11.51341359" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1037" lat="48.10209741" lon="11.51345917" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1038" lat="48.10224516" lon="11.51376438" version="1"><tag k="ele" v="0.97"/></node>
  <node id="1039" lat="48.10242249" lon="11.51413227" version="1"><tag k="ele" v="2.15"/></node>
  <node id="1040" lat="48.10256344" lon="11.51443964" version="1"><tag k="ele" v="3.13"/></node>
  <node id="1041" lat="48.10270134" lon="11.51476771" version="1"><tag k="ele" v="4.15"/></node>
  <node id="1042" lat="48.10284566" lon="11.51513875" version="1"><tag k="ele" v="5.27"/></node>
  <node id="1043" lat="48.10296825" lon="11.51547700" version="1"><tag k="ele" v="6.29"/></node>
  <node id="1044" lat="48.10305010" lon="11.51571908" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1045" lat="48.10308250" lon="11.51581996" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1046" lat="48.10320592" lon="11.51623115" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1047" lat="48.10330448" lon="11.51659330" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1048" lat="48.10338583" lon="11.51692155" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1049" lat="48.10347842" lon="11.51733586" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1050" lat="48.10355164" lon="11.51771465" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1051" lat="48.10362328" lon="11.51813730" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1052" lat="48.10367861" lon="11.51851342" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1053" lat="48.10372083" lon="11.51885928" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1054" lat="48.10376549" lon="11.51932916" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1055" lat="48.10378258" lon="11.51954110" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1056" lat="48.10378788" lon="11.51963444" version="1"><tag k="ele" v="6.76"/></node>
  <node id="1057" lat="48.10381074" lon="11.52006521" version="1"><tag k="ele" v="5.62"/></node>
  <node id="1058" lat="48.10382432" lon="11.52050404" version="1"><tag k="ele" v="4.48"/></node>
  <node id="1059" lat="48.10383596" lon="11.52084185" version="1"><tag k="ele" v="3.60"/></node>
  <node id="1060" lat="48.10384887" lon="11.52128138" version="1"><tag k="ele" v="2.45"/></node>
  <node id="1061" lat="48.10386045" lon="11.52163466" version="1"><tag k="ele" v="1.53"/></node>
  <node id="1062" lat="48.10387469" lon="11.52210595" version="1"><tag k="ele" v="0.30"/></node>
  <node id="1063" lat="48.10388737" lon="11.52252029" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1064" lat="48.10389922" lon="11.52290028" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1065" lat="48.10391331" lon="11.52333619" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1066" lat="48.10392332" lon="11.52368037" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1067" lat="48.10393779" lon="11.52412425" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1068" lat="48.10395021" lon="11.52451657" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1069" lat="48.10396201" lon="11.52490002" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1070" lat="48.10396205" lon="11.52490362" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1071" lat="48.10392874" lon="11.52528584" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1072" lat="48.10389066" lon="11.52572789" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1073" lat="48.10386504" lon="11.52614457" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1074" lat="48.10384980" lon="11.52650055" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1075" lat="48.10384166" lon="11.52692898" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1076" lat="48.10384282" lon="11.52727044" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1077" lat="48.10385534" lon="11.52774853" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1078" lat="48.10387646" lon="11.52814785" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1079" lat="48.10390909" lon="11.52858934" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1080" lat="48.10394491" lon="11.52893896" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1081" lat="48.10394798" lon="11.52897272" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1082" lat="48.10399052" lon="11.52931774" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1083" lat="48.10404976" lon="11.52972580" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1084" lat="48.10412136" lon="11.53015024" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1085" lat="48.10418427" lon="11.53047213" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1086" lat="48.10427065" lon="11.53090565" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1087" lat="48.10434179" lon="11.53126072" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1088" lat="48.10441833" lon="11.53164164" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1089" lat="48.10449464" lon="11.53202246" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1090" lat="48.10458653" lon="11.53248136" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1091" lat="48.10464964" lon="11.53280324" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1092" lat="48.10465802" lon="11.53284237" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1093" lat="48.10472984" lon="11.53320095" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1094" lat="48.10481028" lon="11.53360400" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1095" lat="48.10489801" lon="11.53404043" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1096" lat="48.10495882" lon="11.53434542" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1097" lat="48.10504385" lon="11.53477044" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1098" lat="48.10512198" lon="11.53516678" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1099" lat="48.10520768" lon="11.53558808" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1100" lat="48.10528285" lon="11.53596724" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1101" lat="48.10536048" lon="11.53635994" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1102" lat="48.10542758" lon="11.53668517" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1103" lat="48.10550692" lon="11.53708492" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1104" lat="48.10558268" lon="11.53746757" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1105" lat="48.10567126" lon="11.53790743" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1106" lat="48.10574962" lon="11.53830060" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1107" lat="48.10581070" lon="11.53860481" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1108" lat="48.10588805" lon="11.53899379" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1109" lat="48.10596642" lon="11.53938546" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1110" lat="48.10607521" lon="11.53992981" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1111" lat="48.10007186" lon="11.49999993" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1112" lat="48.10007206" lon="11.50020162" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1113" lat="48.10007194" lon="11.50059301" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1114" lat="48.10007192" lon="11.50094906" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1115" lat="48.10007246" lon="11.50145122" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1116" lat="48.10007173" lon="11.50183238" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1117" lat="48.10007127" lon="11.50225617" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1118" lat="48.10007156" lon="11.50256747" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1119" lat="48.10007302" lon="11.50298694" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1120" lat="48.10007245" lon="11.50336769" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1121" lat="48.10007176" lon="11.50385002" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1122" lat="48.10007105" lon="11.50419969" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1123" lat="48.10007134" lon="11.50458656" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1124" lat="48.10007447" lon="11.50501960" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1125" lat="48.10008878" lon="11.50547007" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1126" lat="48.10010992" lon="11.50586002" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1127" lat="48.10013628" lon="11.50619757" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1128" lat="48.10017444" lon="11.50658186" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1129" lat="48.10023385" lon="11.50705445" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1130" lat="48.10028756" lon="11.50740867" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1131" lat="48.10035764" lon="11.50780821" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1132" lat="48.10042063" lon="11.50812964" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1133" lat="48.10050410" lon="11.50850469" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1134" lat="48.10061346" lon="11.50894234" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1135" lat="48.10070948" lon="11.50928698" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1136" lat="48.10080909" lon="11.50961539" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1137" lat="48.10095663" lon="11.51005440" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1138" lat="48.10107509" lon="11.51037844" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1139" lat="48.10121539" lon="11.51074198" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1140" lat="48.10132489" lon="11.51102445" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1141" lat="48.10148738" lon="11.51144632" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1142" lat="48.10159296" lon="11.51172268" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1143" lat="48.10175674" lon="11.51214500" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1144" lat="48.10187574" lon="11.51245646" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1145" lat="48.10200664" lon="11.51279499" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1146" lat="48.10214963" lon="11.51316546" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1147" lat="48.10221832" lon="11.51334165" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1148" lat="48.10230786" lon="11.51352631" version="1"><tag k="ele" v="0.61"/></node>
  <node id="1149" lat="48.10243790" lon="11.51379596" version="1"><tag k="ele" v="1.48"/></node>
  <node id="1150" lat="48.10259021" lon="11.51411411" version="1"><tag k="ele" v="2.49"/></node>
  <node id="1151" lat="48.10275492" lon="11.51448953" version="1"><tag k="ele" v="3.65"/></node>
  <node id="1152" lat="48.10288712" lon="11.51481035" version="1"><tag k="ele" v="4.62"/></node>
  <node id="1153" lat="48.10301633" lon="11.51515186" version="1"><tag k="ele" v="5.63"/></node>
  <node id="1154" lat="48.10314460" lon="11.51551959" version="1"><tag k="ele" v="6.70"/></node>
  <node id="1155" lat="48.10318010" lon="11.51562511" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1156" lat="48.10325800" lon="11.51587503" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1157" lat="48.10337153" lon="11.51626198" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1158" lat="48.10347397" lon="11.51665389" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1159" lat="48.10356501" lon="11.51703631" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1160" lat="48.10365571" lon="11.51747257" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1161" lat="48.10371882" lon="11.51781532" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1162" lat="48.10378562" lon="11.51823228" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1163" lat="48.10383591" lon="11.51859958" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1164" lat="48.10388229" lon="11.51901711" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1165" lat="48.10391472" lon="11.51938669" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1166" lat="48.10392457" lon="11.51952043" version="1"><tag k="ele" v="7.00"/></node>
  <node id="1167" lat="48.10394320" lon="11.51981733" version="1"><tag k="ele" v="6.23"/></node>
  <node id="1168" lat="48.10395921" lon="11.52019751" version="1"><tag k="ele" v="5.25"/></node>
  <node id="1169" lat="48.10397435" lon="11.52067844" version="1"><tag k="ele" v="3.99"/></node>
  <node id="1170" lat="48.10398637" lon="11.52106175" version="1"><tag k="ele" v="3.00"/></node>
  <node id="1171" lat="48.10399736" lon="11.52142633" version="1"><tag k="ele" v="2.05"/></node>
  <node id="1172" lat="48.10401001" lon="11.52186008" version="1"><tag k="ele" v="0.92"/></node>
  <node id="1173" lat="48.10402565" lon="11.52231372" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1174" lat="48.10403377" lon="11.52262632" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1175" lat="48.10405006" lon="11.52310619" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1176" lat="48.10406191" lon="11.52346595" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1177" lat="48.10407340" lon="11.52387720" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1178" lat="48.10408746" lon="11.52431685" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1179" lat="48.10409843" lon="11.52467328" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1180" lat="48.10410539" lon="11.52490914" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1181" lat="48.10408865" lon="11.52510615" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1182" lat="48.10405326" lon="11.52552516" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1183" lat="48.10402031" lon="11.52595448" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1184" lat="48.10400172" lon="11.52628606" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1185" lat="48.10398724" lon="11.52673651" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1186" lat="48.10398462" lon="11.52712388" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1187" lat="48.10399116" lon="11.52751360" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1188" lat="48.10400593" lon="11.52789015" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1189" lat="48.10402977" lon="11.52828008" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1190" lat="48.10405970" lon="11.52864649" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1191" lat="48.10410314" lon="11.52905102" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1192" lat="48.10415357" lon="11.52943624" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1193" lat="48.10422546" lon="11.52989410" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1194" lat="48.10428512" lon="11.53023004" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1195" lat="48.10436187" lon="11.53060629" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1196" lat="48.10443743" lon="11.53098455" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1197" lat="48.10452994" lon="11.53144909" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1198" lat="48.10460793" lon="11.53183925" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1199" lat="48.10468055" lon="11.53220563" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1200" lat="48.10475108" lon="11.53255177" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1201" lat="48.10482659" lon="11.53293472" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1202" lat="48.10490516" lon="11.53332608" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1203" lat="48.10498588" lon="11.53373007" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1204" lat="48.10505690" lon="11.53408541" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1205" lat="48.10514054" lon="11.53450126" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1206" lat="48.10521300" lon="11.53486991" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1207" lat="48.10530542" lon="11.53532706" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1208" lat="48.10538263" lon="11.53571471" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1209" lat="48.10545135" lon="11.53605794" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1210" lat="48.10552343" lon="11.53641315" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1211" lat="48.10561480" lon="11.53687494" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1212" lat="48.10567754" lon="11.53719240" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1213" lat="48.10575680" lon="11.53758487" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1214" lat="48.10582687" lon="11.53793470" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1215" lat="48.10591192" lon="11.53835893" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1216" lat="48.10599002" lon="11.53875746" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1217" lat="48.10606865" lon="11.53914632" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1218" lat="48.10613878" lon="11.53950126" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1219" lat="48.10621295" lon="11.53986660" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1220" lat="48.10467092" lon="11.53318718" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1221" lat="48.10467935" lon="11.53359052" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1222" lat="48.10465546" lon="11.53399246" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1223" lat="48.10459962" lon="11.53438724" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1224" lat="48.10451261" lon="11.53476916" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1225" lat="48.10439570" lon="11.53513274" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1226" lat="48.10425056" lon="11.53547276" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1227" lat="48.10407928" lon="11.53578430" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1228" lat="48.10388432" lon="11.53606291" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1229" lat="48.10366849" lon="11.53630456" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1230" lat="48.10343490" lon="11.53650579" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1231" lat="48.10060186" lon="11.50970196" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1232" lat="48.10057266" lon="11.51007605" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1233" lat="48.10047979" lon="11.51042607" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1234" lat="48.10032959" lon="11.51072818" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1235" lat="48.10017939" lon="11.51103028" version="1"><tag k="ele" v="0.00"/></node>
  <node id="1236" lat="48.10002919" lon="11.51133239" version="1"><tag k="ele" v="0.00"/></node>
  <way id="100" version="1">
    <nd ref="1000"/>
    <nd ref="1001"/>
    <nd ref="1002"/>
    <nd ref="1003"/>
    <nd ref="1004"/>
    <nd ref="1005"/>
    <nd ref="1006"/>
    <nd ref="1007"/>
    <nd ref="1008"/>
    <nd ref="1009"/>
    <nd ref="1010"/>
    <nd ref="1011"/>
    <nd ref="1012"/>
    <nd ref="1013"/>
    <nd ref="1014"/>
    <nd ref="1015"/>
    <nd ref="1016"/>
    <nd ref="1017"/>
    <nd ref="1018"/>
    <nd ref="1019"/>
    <nd ref="1020"/>
    <nd ref="1021"/>
    <nd ref="1022"/>
    <nd ref="1023"/>
    <nd ref="1024"/>
    <tag k="highway" v="motorway"/>
    <tag k="oneway" v="yes"/>
    <tag k="lanes" v="2"/>
    <tag k="maxspeed" v="120"/>
    <tag k="ref" v="A 99"/>
  </way>
  <way id="101" version="1">
    <nd ref="1024"/>
    <nd ref="1025"/>
    <nd ref="1026"/>
    <nd ref="1027"/>
    <nd ref="1028"/>
    <nd ref="1029"/>
    <nd ref="1030"/>
    <nd ref="1031"/>
    <nd ref="1032"/>
    <nd ref="1033"/>
    <nd ref="1034"/>
    <nd ref="1035"/>
    <nd ref="1036"/>
    <nd ref="1037"/>
    <nd ref="1038"/>
    <nd ref="1039"/>
    <nd ref="1040"/>
    <nd ref="1041"/>
    <nd ref="1042"/>
    <nd ref="1043"/>
    <nd ref="1044"/>
    <tag k="highway" v="motorway"/>
    <tag k="oneway" v="yes"/>
    <tag k="lanes" v="2"/>
    <tag k="maxspeed" v="120"/>
    <tag k="ref" v="A 99"/>
  </way>
  <way id="102" version="1">
    <nd ref="1044"/>
    <nd ref="1045"/>
    <nd ref="1046"/>
    <nd ref="1047"/>
    <nd ref="1048"/>
    <nd ref="1049"/>
    <nd ref="1050"/>
    <nd ref="1051"/>
    <nd ref="1052"/>
    <nd ref="1053"/>
    <nd ref="1054"/>
    <nd ref="1055"/>
    <tag k="highway" v="motorway"/>
    <tag k="oneway" v="yes"/>
    <tag k="lanes" v="2"/>
    <tag k="maxspeed" v="120"/>
    <tag k="ref" v="A 99"/>
    <tag k="bridge" v="yes"/>
    <tag k="layer" v="1"/>
  </way>
  <way id="103" version="1">
    <nd ref="1055"/>
    <nd ref="1056"/>
    <nd ref="1057"/>
    <nd ref="1058"/>
    <nd ref="1059"/>
    <nd ref="1060"/>
    <nd ref="1061"/>
    <nd ref="1062"/>
    <nd ref="1063"/>
    <nd ref="1064"/>
    <nd ref="1065"/>
    <nd ref="1066"/>
    <nd ref="1067"/>
    <nd ref="1068"/>
    <nd ref="1069"/>
    <nd ref="1070"/>
    <nd ref="1071"/>
    <nd ref="1072"/>
    <nd ref="1073"/>
    <nd ref="1074"/>
    <nd ref="1075"/>
    <nd ref="1076"/>
    <nd ref="1077"/>
    <nd ref="1078"/>
    <nd ref="1079"/>
    <nd ref="1080"/>
    <tag k="highway" v="motorway"/>
    <tag k="oneway" v="yes"/>
    <tag k="lanes" v="2"/>
    <tag k="maxspeed" v="120"/>
    <tag k="ref" v="A 99"/>
  </way>
  <way id="104" version="1">
    <nd ref="1080"/>
    <nd ref="1081"/>
    <nd ref="1082"/>
    <nd ref="1083"/>
    <nd ref="1084"/>
    <nd ref="1085"/>
    <nd ref="1086"/>
    <nd ref="1087"/>
    <nd ref="1088"/>
    <nd ref="1089"/>
    <nd ref="1090"/>
    <nd ref="1091"/>
    <nd ref="1092"/>
    <tag k="highway" v="motorway"/>
    <tag k="oneway" v="yes"/>
    <tag k="lanes" v="3"/>
    <tag k="maxspeed" v="120"/>
    <tag k="ref" v="A 99"/>
  </way>
  <way id="105" version="1">
    <nd ref="1092"/>
    <nd ref="1093"/>
    <nd ref="1094"/>
    <nd ref="1095"/>
    <nd ref="1096"/>
    <nd ref="1097"/>
    <nd ref="1098"/>
    <nd ref="1099"/>
    <nd ref="1100"/>
    <nd ref="1101"/>
    <nd ref="1102"/>
    <nd ref="1103"/>
    <nd ref="1104"/>
    <nd ref="1105"/>
    <nd ref="1106"/>
    <nd ref="1107"/>
    <nd ref="1108"/>
    <nd ref="1109"/>
    <nd ref="1110"/>
    <tag k="highway" v="motorway"/>
    <tag k="oneway" v="yes"/>
    <tag k="lanes" v="2"/>
    <tag k="maxspeed" v="120"/>
    <tag k="ref" v="A 99"/>
  </way>
  <way id="106" version="1">
    <nd ref="1219"/>
    <nd ref="1218"/>
    <nd ref="1217"/>
    <nd ref="1216"/>
    <nd ref="1215"/>
    <nd ref="1214"/>
    <nd ref="1213"/>
    <nd ref="1212"/>
    <nd ref="1211"/>
    <nd ref="1210"/>
    <nd ref="1209"/>
    <nd ref="1208"/>
    <nd ref="1207"/>
    <nd ref="1206"/>
    <nd ref="1205"/>
    <nd ref="1204"/>
    <nd ref="1203"/>
    <nd ref="1202"/>
    <nd ref="1201"/>
    <nd ref="1200"/>
    <nd ref="1199"/>
    <nd ref="1198"/>
    <nd ref="1197"/>
    <nd ref="1196"/>
    <nd ref="1195"/>
    <nd ref="1194"/>
    <nd ref="1193"/>
    <nd ref="1192"/>
    <nd ref="1191"/>
    <nd ref="1190"/>
    <nd ref="1189"/>
    <nd ref="1188"/>
    <nd ref="1187"/>
    <nd ref="1186"/>
    <nd ref="1185"/>
    <nd ref="1184"/>
    <nd ref="1183"/>
    <nd ref="1182"/>
    <nd ref="1181"/>
    <nd ref="1180"/>
    <nd ref="1179"/>
    <nd ref="1178"/>
    <nd ref="1177"/>
    <nd ref="1176"/>
    <nd ref="1175"/>
    <nd ref="1174"/>
    <nd ref="1173"/>
    <nd ref="1172"/>
    <nd ref="1171"/>
    <nd ref="1170"/>
    <nd ref="1169"/>
    <nd ref="1168"/>
    <nd ref="1167"/>
    <nd ref="1166"/>
    <tag k="highway" v="motorway"/>
    <tag k="oneway" v="yes"/>
    <tag k="lanes" v="2"/>
    <tag k="maxspeed" v="120"/>
    <tag k="ref" v="A 99"/>
  </way>
  <way id="107" version="1">
    <nd ref="1166"/>
    <nd ref="1165"/>
    <nd ref="1164"/>
    <nd ref="1163"/>
    <nd ref="1162"/>
    <nd ref="1161"/>
    <nd ref="1160"/>
    <nd ref="1159"/>
    <nd ref="1158"/>
    <nd ref="1157"/>
    <nd ref="1156"/>
    <nd ref="1155"/>
    <tag k="highway" v="motorway"/>
    <tag k="oneway" v="yes"/>
    <tag k="lanes" v="2"/>
    <tag k="maxspeed" v="120"/>
    <tag k="ref" v="A 99"/>
    <tag k="bridge" v="yes"/>
    <tag k="layer" v="1"/>
  </way>
  <way id="108" version="1">
    <nd ref="1155"/>
    <nd ref="1154"/>
    <nd ref="1153"/>
    <nd ref="1152"/>
    <nd ref="1151"/>
    <nd ref="1150"/>
    <nd ref="1149"/>
    <nd ref="1148"/>
    <nd ref="1147"/>
    <nd ref="1146"/>
    <nd ref="1145"/>
    <nd ref="1144"/>
    <nd ref="1143"/>
    <nd ref="1142"/>
    <nd ref="1141"/>
    <nd ref="1140"/>
    <nd ref="1139"/>
    <nd ref="1138"/>
    <nd ref="1137"/>
    <nd ref="1136"/>
    <nd ref="1135"/>
    <nd ref="1134"/>
    <nd ref="1133"/>
    <nd ref="1132"/>
    <nd ref="1131"/>
    <nd ref="1130"/>
    <nd ref="1129"/>
    <nd ref="1128"/>
    <nd ref="1127"/>
    <nd ref="1126"/>
    <nd ref="1125"/>
    <nd ref="1124"/>
    <nd ref="1123"/>
    <nd ref="1122"/>
    <nd ref="1121"/>
    <nd ref="1120"/>
    <nd ref="1119"/>
    <nd ref="1118"/>
    <nd ref="1117"/>
    <nd ref="1116"/>
    <nd ref="1115"/>
    <nd ref="1114"/>
    <nd ref="1113"/>
    <nd ref="1112"/>
    <nd ref="1111"/>
    <tag k="highway" v="motorway"/>
    <tag k="oneway" v="yes"/>
    <tag k="lanes" v="2"/>
    <tag k="maxspeed" v="120"/>
    <tag k="ref" v="A 99"/>
  </way>
  <way id="109" version="1">
    <nd ref="1092"/>
    <nd ref="1220"/>
    <nd ref="1221"/>
    <nd ref="1222"/>
    <nd ref="1223"/>
    <nd ref="1224"/>
    <nd ref="1225"/>
    <nd ref="1226"/>
    <nd ref="1227"/>
    <nd ref="1228"/>
    <nd ref="1229"/>
    <nd ref="1230"/>
    <tag k="highway" v="motorway_link"/>
    <tag k="oneway" v="yes"/>
    <tag k="lanes" v="1"/>
    <tag k="maxspeed" v="80"/>
  </way>
  <way id="110" version="1">
    <nd ref="1024"/>
    <nd ref="1231"/>
    <nd ref="1232"/>
    <nd ref="1233"/>
    <nd ref="1234"/>
    <nd ref="1235"/>
    <nd ref="1236"/>
    <tag k="highway" v="service"/>
    <tag k="access" v="delivery"/>
    <tag k="oneway" v="yes"/>
    <tag k="maxspeed" v="30"/>
  </way>
</osm>
