# sourced by language.hp: its commands run in the same session
echo in source-ok.inc
point A 503.46 687.25 192.5
show A
