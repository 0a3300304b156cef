-- prints, then loops until Ctrl-C (sigint.sh)
print("started")
while true do end
