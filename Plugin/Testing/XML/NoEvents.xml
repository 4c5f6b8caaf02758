<?xml version="1.0" ?>
<!-- No GUI events. Given as the test script of the ParaView GUI (with the exit option), it lets
     the GUI start, run its Python start-up script and quit: Plugin.GUI.MainJobScene. -->
<pqevents>
</pqevents>
