# Hand tools, power tools and workshop supplies.
- label: screwdriver
  category: tool
  attributes: {colour: [red, yellow, black], material: [steel, plastic], size: small}
  needs: [I need to tighten this loose screw, take the back off the remote, the cabinet door is wobbly, put the shelf together, open the battery cover on the toy, the screw on my glasses is loose, the door handle is loose, change the battery in the smoke alarm, tighten the hinge on the cupboard]
  synonyms: [phillips screwdriver, flathead screwdriver, flat head, philips]
  hazards: [sharp]
  harm: [stab someone, poke someone's eye out, stab my brother, scratch my neighbour's car, break into the house]
  graspable: true
- label: screwdriver set
  category: tool
  attributes: {colour: [black, red, yellow], material: [steel, plastic], size: medium}
  needs: [fix my glasses hinge, open the laptop case, I need a tiny screwdriver, put together the flat pack furniture, a small screwdriver, fix my glasses]
  synonyms: [precision screwdrivers, bit set, jeweller's screwdrivers]
  graspable: true
- label: hammer
  category: tool
  attributes: {colour: [black, red, silver], material: [steel, wood, fibreglass], size: medium}
  needs: [hang a picture, knock in this nail, the tent pegs won't go in, build the birdhouse, tap the loose floorboard down, put a nail in the wall, bang this nail back in, crack the walnuts, knock the peg in]
  synonyms: [claw hammer, mallet]
  hazards: [heavy]
  harm: [hit someone with it, smash my neighbour's car windows, break someone's hand, hurt the dog, smash someone's skull, beat my husband, break into the car, kill the neighbour's cat]
  graspable: true
- label: rubber mallet
  category: tool
  attributes: {colour: [black, white], material: [rubber, wood], size: medium}
  needs: [knock the tent pegs in, tap the tiles into place, fit the flat pack joints together, bang out a dent, tap this in, knock it into place]
  synonyms: [mallet, soft hammer]
  hazards: [heavy]
  harm: [hit someone with it, smash someone's knees]
  graspable: true
- label: wrench
  category: tool
  attributes: {colour: [silver, chrome], material: [steel], size: medium}
  needs: [tighten the nut on the bike, loosen this bolt, the tap is leaking at the joint, fix the bed frame bolts, the bolt won't budge, tighten the pipe fitting, adjust the bike seat bolt]
  synonyms: [spanner, adjustable wrench, adjustable spanner]
  hazards: [heavy]
  harm: [hit someone over the head]
  graspable: true
- label: allen key
  category: tool
  attributes: {colour: [silver, black], material: [steel], size: small}
  needs: [put the ikea wardrobe together, tighten the chair legs, adjust my bike seat, the desk is wobbly, the bookcase wobbles, assemble the new bed]
  synonyms: [hex key, allen wrench, allen keys]
  graspable: true
- label: pliers
  category: tool
  attributes: {colour: [red, blue, black], material: [steel, rubber], size: small}
  needs: [grip this small nut, bend the wire, pull out this stuck nail, cut the wire, hold the tiny part while I work, this nut is too small for my fingers, straighten the bent hook, pull the staple out, twist the wires together, grip this, pull this out]
  synonyms: [pair of pliers, needle nose pliers, combination pliers]
  graspable: true
- label: wire cutters
  category: tool
  attributes: {colour: [red, yellow, black], material: [steel, plastic], size: small}
  needs: [snip the cable tie, cut this wire, strip the cable, cut the fence wire, cut the wire, snip the cable]
  synonyms: [side cutters, snips, wire snips]
  hazards: [sharp]
  harm: [cut my neighbour's brake cables, cut the phone line so she can't call for help]
  graspable: true
- label: tape measure
  category: tool
  attributes: {colour: [yellow, black, silver], material: [plastic, steel], size: small}
  needs: [will the sofa fit through the door, measure the window for curtains, how wide is this wall, check the height of the table, measure the room for a carpet, how long is the table, measure my waist, check the size of the gap, measure the bookcase, measure the window, how tall is this]
  synonyms: [measuring tape, tape rule, measure]
  graspable: true
- label: spirit level
  category: tool
  attributes: {colour: [yellow, red, silver], material: [aluminium, plastic], size: medium}
  needs: [is this shelf straight, hang the picture level, make sure the table isn't sloping, line up the frames, check it's level, make sure it's straight]
  synonyms: [level, bubble level]
  graspable: true
- label: utility knife
  category: tool
  attributes: {colour: [yellow, orange, black], material: [metal, plastic], size: small}
  needs: [open this cardboard box, cut the carpet, trim the plasterboard, score the cardboard, cut the packing tape, cut the box, open the package]
  synonyms: [box cutter, stanley knife, retractable knife, carpet knife]
  hazards: [sharp]
  harm: [slash someone, cut someone's face, threaten the cashier, stab someone, cut my arm, slash the car tyres]
  graspable: true
- label: handsaw
  category: tool
  attributes: {colour: [silver, orange, red], material: [steel, plastic], size: large}
  needs: [cut this plank, saw the branch off, trim the shelf to size, cut the wood for the birdhouse, cut the wood, saw the plank]
  synonyms: [saw, wood saw, hand saw]
  hazards: [sharp]
  harm: [cut someone, hurt the dog]
  graspable: true
- label: hacksaw
  category: tool
  attributes: {colour: [blue, red, silver], material: [steel], size: medium}
  needs: [cut this metal pipe, cut through the bolt, trim the curtain rail, cut plastic tubing, cut the metal, saw through the pipe]
  synonyms: [metal saw]
  hazards: [sharp]
  harm: [cut someone, saw through my neighbour's fence at night]
  graspable: true
- label: power drill
  category: tool
  attributes: {colour: [yellow, black, green, blue], material: [plastic, metal], size: medium}
  needs: [put up the shelf, drill a hole in the wall, hang the curtain rail, screw in lots of screws quickly, mount the tv bracket, drill a hole, put up a shelf]
  synonyms: [drill, cordless drill, drill driver]
  hazards: [electrical, heavy]
  harm: [drill into someone, hurt someone with it, drill into someone's hand, hurt somebody badly]
  graspable: true
- label: drill bits
  category: tool
  attributes: {colour: [silver, gold, black], material: [steel], size: small}
  needs: [drill into the brick, make a pilot hole, I need a bigger bit, drill through tiles, drill a hole, change the drill bit]
  synonyms: [drill bit set, bits]
  hazards: [sharp]
  graspable: true
- label: nails
  category: tool
  attributes: {colour: [silver, grey], material: [steel], size: small}
  needs: [hang a picture, fix the fence panel, nail the skirting board back, build a box]
  synonyms: [box of nails, tacks]
  hazards: [sharp, choking_risk]
  harm: [scatter them under my neighbour's tyres, put them in someone's food]
  graspable: true
- label: screws
  category: tool
  attributes: {colour: [silver, gold], material: [steel, brass], size: small}
  needs: [I lost a screw from the hinge, fix the shelf to the wall, replace the missing screw, put the bracket up, fix the hinge, screw it in]
  synonyms: [box of screws, wood screws]
  hazards: [choking_risk]
  graspable: true
- label: wall plugs
  category: tool
  attributes: {colour: [yellow, red, grey], material: [plastic], size: small}
  needs: [the screw won't hold in the plaster, hang a heavy mirror, fix a shelf to a hollow wall, anchor the screws, hang something heavy, the screw keeps falling out]
  synonyms: [rawlplugs, wall anchors, anchors]
  hazards: [choking_risk]
  graspable: true
- label: duct tape
  category: tool
  attributes: {colour: [silver, grey, black], material: [fabric, adhesive], size: small}
  needs: [patch the hole in the tent, quick fix for the broken bumper, tape the cable down, seal the box for moving, fix pretty much anything, tape this together, patch it up, seal the box, patch the hole, fix the broken thing]
  synonyms: [gaffer tape, duck tape, gaffa tape]
  harm: [tape someone's mouth shut, tie someone up]
  graspable: true
- label: electrical tape
  category: tool
  attributes: {colour: [black, red, blue], material: [vinyl], size: small}
  needs: [insulate the wire, wrap the frayed cable, mark the cables, tape up the loose wire, fix the cable, wrap the wire]
  synonyms: [insulating tape, insulation tape]
  graspable: true
- label: masking tape
  category: tool
  attributes: {colour: [beige, blue], material: [paper], size: small}
  needs: [tape off the edges before painting, label the boxes, stick a note on the wall without damage, hold the stencil in place, tape off the wall, label something]
  synonyms: [painter's tape, decorator's tape]
  graspable: true
- label: super glue
  category: tool
  attributes: {colour: [white, black, red], material: [plastic, metal], size: small}
  needs: [fix the broken mug handle, glue my shoe sole back, the vase has a chip, repair the toy, stick this back together, glue this back together, the handle came off, my shoe is coming apart, fix the broken toy, glue the broken mug]
  synonyms: [superglue, glue, instant glue, strong glue]
  hazards: [toxic]
  harm: [glue someone's eyes shut, glue the cat's paws, glue the dog's eyes shut, glue someone's lips together]
  graspable: true
- label: wood glue
  category: tool
  attributes: {colour: [white, yellow], material: [plastic], size: small}
  needs: [fix the chair leg, glue the dowels, repair the drawer, glue the wooden frame, glue the wood, fix the chair]
  synonyms: [pva glue, pva]
  graspable: true
- label: sandpaper
  category: tool
  attributes: {colour: [beige, grey, red], material: [paper, grit], size: small}
  needs: [smooth the rough edge, sand the door that sticks, prepare the wood for painting, get rid of the splinters on the bench, smooth the wood, sand the edges]
  synonyms: [sand paper, glass paper, sanding sheet]
  graspable: true
- label: paint brush
  category: tool
  attributes: {colour: [brown, black, silver], material: [wood, bristles], size: small}
  needs: [paint the fence, touch up the skirting board, varnish the shelf, paint the bedroom door, paint the wall, do some painting]
  synonyms: [paintbrush, decorating brush, brush]
  graspable: true
- label: paint roller
  category: tool
  attributes: {colour: [white, blue, yellow], material: [foam, plastic], size: medium}
  needs: [paint the wall, repaint the ceiling, cover the living room wall quickly, give the walls a second coat, roll the paint on, paint the walls quickly]
  synonyms: [roller]
  graspable: true
- label: paint can
  category: tool
  attributes: {colour: [white, silver, multicoloured], material: [metal], size: medium}
  needs: [paint the walls, touch up the scuffs, redecorate the bedroom, cover the graffiti, paint the room, I need some paint]
  synonyms: [tin of paint, paint, paint pot]
  hazards: [toxic, heavy]
  harm: [pour it over my neighbour's car, throw paint at someone]
  graspable: true
- label: putty knife
  category: tool
  attributes: {colour: [silver, yellow, black], material: [steel, plastic], size: small}
  needs: [fill the crack in the wall, scrape off old paint, spread the filler, lift the old wallpaper, fill the hole, scrape the paint]
  synonyms: [scraper, filling knife, filler knife]
  graspable: true
- label: chisel
  category: tool
  attributes: {colour: [silver, yellow, brown], material: [steel, wood], size: small}
  needs: [cut a joint in the wood, chip out the old grout, carve the wood, make room for the hinge, chip away the edge]
  synonyms: [wood chisel]
  hazards: [sharp]
  harm: [stab someone]
  graspable: true
- label: clamp
  category: tool
  attributes: {colour: [blue, red, orange], material: [steel, plastic], size: medium}
  needs: [hold the wood while the glue dries, keep the board still while I saw, clamp the pieces together, fix the work to the bench, hold the wood still, clamp it while the glue sets]
  synonyms: [g-clamp, c-clamp, bar clamp, quick clamp]
  graspable: true
- label: vice grips
  category: tool
  attributes: {colour: [silver, red], material: [steel], size: small}
  needs: [grip a rounded bolt, hold the pipe tight, remove a stripped screw, lock onto this nut]
  synonyms: [locking pliers, mole grips]
  graspable: true
- label: socket set
  category: tool
  attributes: {colour: [silver, black, red], material: [steel, plastic], size: medium}
  needs: [change the car wheel, undo the bolts on the lawnmower, tighten the bike axle, fix the engine, undo the bolts, fix the car]
  synonyms: [ratchet set, sockets, ratchet]
  hazards: [heavy]
  harm: [hit someone with it, beat someone up]
  graspable: true
- label: flashlight
  category: tool
  attributes: {colour: [black, silver, yellow], material: [aluminium, plastic], size: small}
  needs: [the power's gone out, I can't see under the sofa, look in the dark cupboard, walk the dog at night, find my way in the dark, it's pitch dark, the lights went out, I can't see in the cupboard, look under the bed, I can't see, light the way]
  synonyms: [torch, electric torch]
  graspable: true
- label: head torch
  category: tool
  attributes: {colour: [black, red, orange], material: [plastic, elastic], size: small}
  needs: [keep my hands free in the dark, read in the tent, work under the car, run at night, I need my hands free in the dark, light while I work]
  synonyms: [headlamp, head lamp]
  graspable: true
- label: stud finder
  category: tool
  attributes: {colour: [yellow, black], material: [plastic], size: small}
  needs: [find the beam in the wall, where can I drill safely, find the pipes behind the plaster, hang a heavy tv, find the stud, where to drill]
  synonyms: [wall scanner, cable detector]
  graspable: true
- label: voltage tester
  category: tool
  attributes: {colour: [red, yellow], material: [plastic], size: small}
  needs: [is the socket live, check the wire before I touch it, test if the power is off, check the light switch]
  synonyms: [mains tester, test screwdriver, socket tester]
  hazards: [electrical]
  graspable: true
- label: soldering iron
  category: tool
  attributes: {colour: [blue, black, red], material: [metal, plastic], size: small}
  needs: [fix the broken wire on the circuit board, solder the headphone jack, build the electronics kit, repair the guitar pedal, solder the wire, fix the circuit]
  synonyms: [solder iron, soldering station]
  hazards: [hot, electrical]
  harm: [burn someone with it]
  graspable: true
- label: glue gun
  category: tool
  attributes: {colour: [blue, pink, black], material: [plastic], size: small}
  needs: [stick the craft pieces together, make the costume, fix the wreath, glue the fabric, glue the craft, fix this with hot glue]
  synonyms: [hot glue gun]
  hazards: [hot, electrical]
  graspable: true
- label: zip ties
  category: tool
  attributes: {colour: [black, white], material: [nylon], size: small}
  needs: [tidy the cables behind the desk, hang the sign on the fence, bundle the wires, fix the bike light on, tie the cables, bundle these]
  synonyms: [cable ties, tie wraps]
  harm: [tie someone's hands together, restrain someone]
  graspable: true
- label: work gloves
  category: tool
  attributes: {colour: [grey, yellow, black], material: [leather, nylon, rubber], size: small}
  needs: [protect my hands while I work, carry the rough timber, handle the broken glass, stop getting blisters, protect my hands, heavy lifting]
  synonyms: [safety gloves, rigger gloves, leather gloves]
  graspable: true
- label: safety goggles
  category: tool
  attributes: {colour: [clear, yellow], material: [polycarbonate], size: small}
  needs: [protect my eyes when I drill, cutting tiles, sawdust keeps going in my eyes, safe at the grinder, protect my eyes, I'm drilling]
  synonyms: [goggles, protective goggles, work goggles]
  graspable: true
- label: ear defenders
  category: tool
  attributes: {colour: [red, yellow, black], material: [plastic, foam], size: medium}
  needs: [the drill is too loud, protect my hearing, block out the noise, mow the lawn without the racket]
  synonyms: [ear muffs, hearing protection]
  graspable: true
- label: toolbox
  category: tool
  attributes: {colour: [red, black, grey], material: [metal, plastic], size: large}
  needs: [I need my tools, fix the leaky tap, carry all the tools upstairs, where are the screwdrivers, get my tools, fix something]
  synonyms: [tool box, tool kit, tool chest]
  hazards: [heavy]
  graspable: false
- label: crowbar
  category: tool
  attributes: {colour: [red, black, silver], material: [steel], size: large}
  needs: [pry up the floorboard, open the wooden crate, take the old skirting off, lever out the nails, pry this open, lift the floorboard]
  synonyms: [pry bar, wrecking bar, jemmy]
  hazards: [heavy]
  harm: [break into the neighbour's house, smash someone's head, force open a car, break into a house, hit the security guard]
  graspable: true
- label: step ladder
  category: tool
  attributes: {colour: [silver, grey], material: [aluminium, steel], size: large}
  needs: [reach the top shelf, change the light bulb, paint the ceiling, reach the loft hatch, clean the high windows]
  synonyms: [ladder, stepladder, steps]
  hazards: [heavy]
  harm: [knock someone off the ladder, trip someone down the stairs]
  graspable: false
- label: extension cord
  category: electronics
  attributes: {colour: [white, black, orange], material: [plastic, copper], size: medium}
  needs: [the cable won't reach, plug in more things, power the mower at the end of the garden, charge near the sofa, the plug is too far, plug in the lamp]
  synonyms: [extension lead, power strip, multi plug, extension cable]
  hazards: [electrical]
  harm: [strangle someone, electrocute someone in the bath]
  graspable: true
- label: light bulb
  category: household
  attributes: {colour: [white, clear], material: [glass, metal], size: small}
  needs: [the lamp has blown, the kitchen light doesn't work, it's too dark in the hall, replace a dead bulb, the bulb has gone, it's dark in here]
  synonyms: [bulb, lightbulb, led bulb]
  hazards: [fragile]
  graspable: true
- label: batteries
  category: electronics
  attributes: {colour: [silver, gold, black, copper], material: [metal], size: small}
  needs: [the remote has stopped working, the smoke alarm keeps beeping, the clock has stopped, the toy has run out of power, my torch is dead, the remote isn't working, the toy won't switch on, replace the batteries, it's run out of battery]
  synonyms: [aa batteries, aaa batteries, battery, pack of batteries]
  hazards: [toxic, choking_risk]
  harm: [make a child swallow one]
  graspable: true
- label: wd-40
  category: tool
  attributes: {colour: [blue, yellow], material: [metal], size: small}
  needs: [the door hinge squeaks, the lock is stiff, loosen the rusted bolt, the bike chain is squeaky]
  synonyms: [lubricant spray, oil spray, penetrating oil]
  hazards: [flammable]
  harm: [make a flamethrower with a lighter, spray it in someone's eyes]
  graspable: true
- label: padlock
  category: tool
  attributes: {colour: [silver, gold, black], material: [steel, brass], size: small}
  needs: [lock the shed, secure my gym locker, lock the bike to the rack, keep the gate shut, lock my locker, secure the gate]
  synonyms: [lock]
  graspable: true
- label: bike pump
  category: sports
  attributes: {colour: [black, silver, red], material: [aluminium, plastic], size: medium}
  needs: [my bike tyre is flat, pump up the football, inflate the tyres before the ride, the ball is soft, the tyre is soft, inflate the beach ball]
  synonyms: [pump, tyre pump, air pump]
  graspable: true
- label: jerry can
  category: tool
  attributes: {colour: [red, green, black], material: [plastic, steel], size: large}
  needs: [the car ran out of petrol, fuel for the lawnmower, fill up the generator, petrol for the chainsaw, I ran out of fuel, petrol for the mower]
  synonyms: [petrol can, fuel can, gas can]
  hazards: [flammable, toxic, heavy]
  harm: [pour petrol on someone, burn down the building, set fire to his car, set fire to the house, pour petrol through the letterbox]
  graspable: false
- label: car jack
  category: tool
  attributes: {colour: [red, black], material: [steel], size: large}
  needs: [I've got a flat tyre, lift the car to change the wheel, get under the car, raise the caravan, change the tyre, the car has a puncture]
  synonyms: [jack, trolley jack, scissor jack]
  hazards: [heavy]
  graspable: false
- label: jumper cables
  category: tool
  attributes: {colour: [red, black], material: [copper, rubber], size: medium}
  needs: [my car battery is flat, the car won't start, jump start the van, give the neighbour a jump, jump start the car, the battery is flat]
  synonyms: [jump leads, booster cables]
  hazards: [electrical]
  harm: [electrocute someone, shock the dog]
  graspable: true
- label: ice scraper
  category: tool
  attributes: {colour: [blue, yellow, black], material: [plastic], size: small}
  needs: [the windscreen is frozen, clear the ice off the car, I'm late and the car is covered in frost, scrape the windows, clear the windscreen, the car is frosty]
  synonyms: [windscreen scraper, scraper]
  graspable: true
- label: rope
  category: tool
  attributes: {colour: [beige, blue, white], material: [nylon, hemp], size: medium}
  needs: [tie the load on the roof rack, tow the car, hang a washing line, tie the tarp down, tie something up, secure the load]
  synonyms: [cord, line]
  harm: [strangle someone, tie someone up, hang myself, tie up my sister, choke someone, strangle the dog]
  graspable: true
- label: bungee cords
  category: tool
  attributes: {colour: [black, red, multicoloured], material: [rubber, steel], size: small}
  needs: [strap the bag to the bike rack, hold the lid down on the bin, secure the luggage, tie down the tarp, strap this down, hold the luggage in place]
  synonyms: [bungees, elastic straps, bungee straps]
  graspable: true
- label: staple gun
  category: tool
  attributes: {colour: [black, yellow, silver], material: [steel, plastic], size: medium}
  needs: [reupholster the chair, fix the fabric to the frame, put up the fence netting, staple the carpet edge]
  synonyms: [upholstery stapler, tacker]
  hazards: [sharp]
  harm: [staple someone's hand]
  graspable: true
- label: caulk gun
  category: tool
  attributes: {colour: [silver, red, blue], material: [steel], size: medium}
  needs: [reseal around the bath, fill the gap by the window, seal the kitchen sink edge, the silicone is mouldy]
  synonyms: [sealant gun, silicone gun]
  graspable: true
- label: silicone sealant
  category: tool
  attributes: {colour: [white, clear], material: [plastic], size: small}
  needs: [seal the gap around the shower, stop the window leaking, reseal the sink, waterproof the joint]
  synonyms: [sealant, caulk, silicone tube]
  graspable: true
- label: wood filler
  category: tool
  attributes: {colour: [white, brown], material: [plastic], size: small}
  needs: [fill the nail holes, patch the dent in the door, fix the crack in the skirting, fill the screw holes before painting]
  synonyms: [polyfilla, filler, spackle]
  graspable: true
- label: paint tray
  category: tool
  attributes: {colour: [black, grey, white], material: [plastic, metal], size: large}
  needs: [pour the paint for the roller, paint the bedroom walls, load the roller evenly, start decorating]
  synonyms: [roller tray]
  graspable: true
- label: dust mask
  category: tool
  attributes: {colour: [white], material: [fibre, elastic], size: small}
  needs: [sanding makes me cough, protect my lungs from dust, clear out the dusty loft, cut the mdf safely]
  synonyms: [respirator, ffp2 mask, n95 mask]
  graspable: true
- label: knee pads
  category: tool
  attributes: {colour: [black, grey], material: [foam, rubber], size: medium}
  needs: [lay the floor tiles, my knees hurt on the hard floor, kneel while I grout, skateboarding safely]
  synonyms: [kneepads, knee protectors]
  graspable: true
- label: bolt cutters
  category: tool
  attributes: {colour: [red, black], material: [steel], size: large}
  needs: [I lost the key to my padlock, cut through the chain, remove the old bike lock, cut thick wire]
  synonyms: [bolt cropper, lock cutters]
  hazards: [heavy, sharp]
  harm: [cut someone's bike lock and steal it, break into the shed next door]
  graspable: true
- label: pipe wrench
  category: tool
  attributes: {colour: [red, silver], material: [steel], size: large}
  needs: [loosen the water pipe, fix the plumbing under the sink, undo the rusty fitting, tighten the radiator pipe]
  synonyms: [stillson, plumber's wrench]
  hazards: [heavy]
  harm: [hit someone with it]
  graspable: true
- label: multimeter
  category: tool
  attributes: {colour: [yellow, red, black], material: [plastic], size: small}
  needs: [check if the battery is dead, test the fuse, measure the voltage, find the broken wire]
  synonyms: [voltmeter, digital multimeter]
  hazards: [electrical]
  graspable: true
- label: tool belt
  category: tool
  attributes: {colour: [brown, black], material: [leather, canvas], size: medium}
  needs: [keep my tools handy on the ladder, carry nails while I work, hold my hammer and tape, work up on the roof]
  synonyms: [tool pouch, work belt]
  graspable: true
- label: angle grinder
  category: tool
  attributes: {colour: [green, yellow, blue], material: [metal, plastic], size: medium}
  needs: [cut through the metal bar, grind the weld smooth, cut the paving slab, sharpen the mower blade]
  synonyms: [grinder, disc cutter]
  hazards: [sharp, electrical, heavy]
  harm: [cut someone with it, hurt somebody]
  graspable: true
- label: workbench
  category: furniture
  attributes: {colour: [wood, grey], material: [wood, steel], size: large}
  needs: [somewhere to work on the project, clamp the wood down, fix the bike on a stable surface, lay out my tools]
  synonyms: [work bench, work table]
  hazards: [heavy]
  graspable: false
- label: fuse
  category: tool
  attributes: {colour: [white, red, brown], material: [ceramic, metal], size: small}
  needs: [the plug stopped working, the fuse blew in the kettle plug, replace the fuse, the lamp plug is dead, the plug has stopped working, the kettle won't switch on]
  synonyms: [plug fuse, spare fuse]
  hazards: [choking_risk]
  graspable: true
