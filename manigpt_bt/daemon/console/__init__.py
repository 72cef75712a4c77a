"""The web console's static files (index.html, console.css, console.js), served by
:mod:`manigpt_bt.daemon.console_routes`. A package only so that the files install as package data."""
