-- a runaway loop: the instruction budget stops it
while true do end
