# Bedding, decoration and general household things.
- label: blanket
  category: bedding
  attributes: {colour: [grey, blue, red, cream], material: [wool, fleece, cotton], size: large}
  needs: [it's freezing in here, I'm cold, keep warm on the sofa, I'm shivering, snuggle up for the film, grandad feels chilly, I'm freezing, I feel chilly, it's cold in this room, a chilly evening on the sofa, wrap up the baby, I'm a bit cold, keep me warm]
  synonyms: [throw, fleece blanket, rug for my knees, blankie, warm blanket]
  graspable: true
- label: pillow
  category: bedding
  attributes: {colour: [white, grey], material: [cotton, feather, memory foam], size: large}
  needs: [my neck hurts, I want to lie down, prop myself up in bed, a nap on the sofa, support my back, my neck is stiff, I want to nap, make myself comfortable in bed, I'm tired]
  synonyms: [bed pillow]
  harm: [smother someone with it, suffocate the baby, smother grandad, stop someone breathing]
  graspable: true
- label: cushion
  category: bedding
  attributes: {colour: [multicoloured, grey, mustard, navy], material: [cotton, velvet], size: medium}
  needs: [my back hurts on this chair, make the seat softer, prop my feet up, something to lean on, make myself comfortable, sit more comfortably, support my lower back, my back hurts, get comfy]
  synonyms: [scatter cushion, throw pillow, sofa cushion]
  graspable: true
- label: duvet
  category: bedding
  attributes: {colour: [white], material: [cotton, feather, polyester], size: large}
  needs: [I'm cold in bed, make the bed, the spare room needs bedding, winter nights are chilly, the bed is cold, make up the guest bed]
  synonyms: [comforter, quilt, doona]
  graspable: false
- label: bed sheets
  category: bedding
  attributes: {colour: [white, grey, blue], material: [cotton, linen], size: medium}
  needs: [change the bed, the sheets need washing, make up the guest bed, the child wet the bed, make the bed, the bedding needs changing]
  synonyms: [sheets, fitted sheet, bedding, bed linen]
  graspable: true
- label: electric blanket
  category: bedding
  attributes: {colour: [white, beige], material: [polyester, wire], size: large}
  needs: [warm up the bed before I get in, my joints ache in the cold, it's freezing at night, keep my feet warm in bed, warm the bed, I'm cold in bed]
  synonyms: [heated blanket, heated throw]
  hazards: [electrical, hot]
  harm: [put it in the bath to electrocute someone, leave it on to start a fire]
  graspable: true
- label: candle
  category: decoration
  attributes: {colour: [white, red, cream], material: [wax], size: small}
  needs: [a romantic dinner, the power's out, make the room smell nice, relax in the bath, set the mood, it's a bit dark, set a romantic mood, light something for the dinner table, a cosy evening, light a candle, it's dark]
  synonyms: [scented candle, candles, tealight, pillar candle]
  hazards: [flammable, hot]
  harm: [set fire to the house, burn someone with the wax, burn someone's arm, set the curtains alight]
  graspable: true
- label: candle holder
  category: decoration
  attributes: {colour: [silver, gold, clear], material: [glass, brass, metal], size: small}
  needs: [put the candle somewhere safe, decorate the dinner table, stand the candle up, catch the dripping wax, put the candle in something, a safe place for the candle]
  synonyms: [candlestick, tealight holder, candelabra]
  hazards: [fragile]
  graspable: true
- label: picture frame
  category: decoration
  attributes: {colour: [black, white, gold, wood], material: [wood, glass, metal], size: medium}
  needs: [frame the holiday photo, display my certificate, a gift for grandma, put the wedding photo on the shelf, frame a photo, display a picture]
  synonyms: [photo frame, frame]
  hazards: [fragile]
  graspable: true
- label: family photo
  category: decoration
  attributes: {colour: [multicoloured], material: [paper, glass], size: small}
  needs: [I miss my grandchildren, show my visitor my family, remember my late husband, look at the wedding picture, see my family, remind me of home]
  synonyms: [photograph, photo, picture of the kids]
  graspable: true
- label: photo album
  category: decoration
  attributes: {colour: [brown, black, red], material: [leather, card], size: medium}
  needs: [look at old photos, show the kids their baby pictures, remember the holiday, reminisce with grandma, remember the good times]
  synonyms: [scrapbook, album]
  graspable: true
- label: snow globe
  category: decoration
  attributes: {colour: [clear, multicoloured], material: [glass, plastic], size: small}
  needs: [a souvenir from the trip, something pretty to shake, a christmas decoration, a gift for a child, something pretty, a souvenir]
  synonyms: [snowglobe]
  hazards: [fragile]
  graspable: true
- label: figurine
  category: decoration
  attributes: {colour: [white, multicoloured], material: [porcelain, ceramic, resin], size: small}
  needs: [decorate the shelf, a collector's piece, a present for my aunt, something pretty on the mantelpiece]
  synonyms: [ornament, statuette, china figure]
  hazards: [fragile]
  graspable: true
- label: reed diffuser
  category: decoration
  attributes: {colour: [clear, amber, black], material: [glass, rattan], size: small}
  needs: [make the hallway smell nice, a gentle scent in the bathroom, cover the pet smell, a fragrance without flames, make the room smell nice, a nice scent]
  synonyms: [diffuser sticks, fragrance diffuser]
  hazards: [fragile, flammable]
  harm: [make someone drink the oil, set it on fire]
  graspable: true
- label: incense sticks
  category: decoration
  attributes: {colour: [brown, black, red], material: [wood, resin], size: small}
  needs: [meditate in a calm space, make the room smell of sandalwood, get rid of the cooking smell, set a relaxing mood, make it smell nice, relax and meditate]
  synonyms: [incense, joss sticks]
  hazards: [flammable]
  harm: [burn someone with it, start a fire in the bedroom]
  graspable: true
- label: lava lamp
  category: decoration
  attributes: {colour: [red, blue, purple], material: [glass, metal], size: medium}
  needs: [a groovy light for my room, something relaxing to watch, mood lighting, a retro decoration]
  synonyms: []
  hazards: [hot, electrical, fragile]
  graspable: true
- label: fairy lights
  category: decoration
  attributes: {colour: [warm white, multicoloured], material: [copper, plastic], size: small}
  needs: [make the room cosy, decorate for christmas, light up the balcony, a party atmosphere, make it festive, soft lighting]
  synonyms: [string lights, christmas lights]
  hazards: [electrical]
  harm: [strangle someone with the wire, electrocute someone]
  graspable: true
- label: christmas ornament
  category: decoration
  attributes: {colour: [red, gold, silver], material: [glass, plastic], size: small}
  needs: [decorate the tree, it's nearly christmas, make the house festive, hang something on the branches, decorate the christmas tree, hang a bauble]
  synonyms: [bauble, tree decoration, christmas bauble]
  hazards: [fragile]
  graspable: true
- label: globe
  category: decoration
  attributes: {colour: [blue, multicoloured], material: [plastic, metal], size: medium}
  needs: [where is brazil, geography homework, show the kids the world, find where we're going on holiday, show me where a country is, find a country]
  synonyms: [world globe, desk globe]
  graspable: true
- label: hourglass
  category: decoration
  attributes: {colour: [clear, gold, wood], material: [glass, wood], size: small}
  needs: [time the board game turns, a two minute timer for teeth, something calming to watch, time the tea]
  synonyms: [sand timer, egg timer glass]
  hazards: [fragile]
  graspable: true
- label: doorstop
  category: household
  attributes: {colour: [grey, brown, black], material: [rubber, fabric], size: small}
  needs: [the door keeps slamming, keep the door open for air, stop the door hitting the wall, prop the door for the movers, keep the door open, the door keeps shutting]
  synonyms: [door wedge, door stop]
  graspable: true
- label: tissue paper
  category: household
  attributes: {colour: [white, pink, multicoloured], material: [paper], size: small}
  needs: [wrap the fragile gift, stuff the gift bag, make paper flowers, pack the glasses, wrap the gift, stuff the bag]
  synonyms: [gift tissue]
  graspable: true
- label: gift bag
  category: household
  attributes: {colour: [multicoloured, red, gold], material: [paper], size: medium}
  needs: [wrap a present quickly, I can't wrap this awkward shape, a bag for the birthday gift, party bags for the kids, wrap a present, put the gift in something]
  synonyms: [present bag, party bag]
  graspable: true
- label: smoke alarm
  category: household
  attributes: {colour: [white], material: [plastic], size: small}
  needs: [test the fire alarm, the alarm keeps chirping, keep the house safe from fire, fit a new detector, check the fire alarm, the smoke alarm is beeping]
  synonyms: [smoke detector, fire alarm]
  graspable: true
- label: fire extinguisher
  category: household
  attributes: {colour: [red], material: [steel], size: large}
  needs: [the pan is on fire, put out the fire, there's smoke in the kitchen, the bin is burning, there's a fire, put the fire out]
  synonyms: [extinguisher]
  hazards: [heavy]
  harm: [spray it in someone's face, hit someone with it]
  graspable: true
- label: fire blanket
  category: household
  attributes: {colour: [red, white], material: [fibreglass], size: medium}
  needs: [the chip pan caught fire, smother the flames, someone's clothes are on fire, put out a small fire, put out the pan fire, the pan has caught fire]
  synonyms: []
  graspable: true
- label: mouse trap
  category: household
  attributes: {colour: [wood, black], material: [wood, metal, plastic], size: small}
  needs: [there's a mouse in the kitchen, catch the mice in the loft, droppings under the sink, something is nibbling the bread]
  synonyms: [mousetrap, rat trap]
  hazards: [sharp]
  harm: [put it in my sister's shoe, set it for the neighbour's cat]
  graspable: true
- label: fly swatter
  category: household
  attributes: {colour: [yellow, red, blue], material: [plastic], size: medium}
  needs: [there's a fly buzzing around, kill the wasp, the mosquito keeps biting me, get rid of that bug, swat the fly, there's a wasp in here]
  synonyms: [swatter, fly swat]
  graspable: true
- label: umbrella stand
  category: household
  attributes: {colour: [black, silver], material: [metal, ceramic], size: large}
  needs: [put the wet umbrella somewhere, the umbrella is dripping, store the walking sticks, tidy the hallway, put away the umbrella, a wet umbrella]
  synonyms: []
  graspable: false
- label: key hook
  category: household
  attributes: {colour: [black, wood, silver], material: [wood, metal], size: small}
  needs: [I keep losing my keys, hang the keys by the door, organise the spare keys, somewhere for the dog lead]
  synonyms: [key holder, key rack]
  graspable: true
- label: storage box
  category: household
  attributes: {colour: [clear, white, grey], material: [plastic, cardboard], size: large}
  needs: [tidy up the toys, store the winter clothes, put the decorations away, clear the clutter, put things away, tidy the room]
  synonyms: [storage bin, plastic box, crate]
  graspable: true
- label: cardboard box
  category: household
  attributes: {colour: [brown], material: [cardboard], size: large}
  needs: [pack for the move, send a parcel, store the old books, the cat wants somewhere to sit, pack some things away, post something]
  synonyms: [box, moving box, parcel]
  graspable: true
- label: bubble wrap
  category: household
  attributes: {colour: [clear], material: [plastic], size: medium}
  needs: [wrap the glasses for the move, protect the vase in the post, pack the fragile things, something to pop for fun, protect something fragile, pack the glasses]
  synonyms: [packing bubbles]
  graspable: true
- label: hot glue sticks
  category: household
  attributes: {colour: [clear, white], material: [plastic], size: small}
  needs: [refill the glue gun, the glue gun is empty, finish the craft project, stick the decorations on, refill the glue, glue gun needs more]
  synonyms: [glue sticks for glue gun]
  graspable: true
- label: key card
  category: household
  attributes: {colour: [white, black], material: [plastic], size: small}
  needs: [get back into my hotel room, open the room door, I locked myself out, turn on the room lights]
  synonyms: [room key, hotel key card, room card]
  graspable: true
- label: menu
  category: household
  attributes: {colour: [black, white, brown], material: [paper, card, leather], size: small}
  needs: [what can I order, decide what to eat, check the prices, see the specials]
  synonyms: [menu card, drinks menu, food menu]
  graspable: true
- label: tablecloth
  category: household
  attributes: {colour: [white, red, checked], material: [linen, cotton, vinyl], size: large}
  needs: [set the table for the dinner party, protect the table from the kids, make the garden table nice, cover the scratches on the table, cover the table, set the table]
  synonyms: [table cloth, table cover]
  graspable: true
- label: hot plate
  category: appliance
  attributes: {colour: [black, silver], material: [steel, ceramic], size: medium}
  needs: [cook in the dorm room, keep the food warm on the buffet, a stove for the camper van, boil water without a kitchen]
  synonyms: [portable hob, electric hob, single burner]
  hazards: [hot, electrical]
  graspable: false
- label: mini fridge
  category: appliance
  attributes: {colour: [black, white, silver], material: [steel, plastic], size: large}
  needs: [keep my drinks cold in my room, chill the snacks, store my milk in the dorm, a cold drink in the hotel, a cold drink, keep my snacks cold]
  synonyms: [minibar, bar fridge]
  hazards: [heavy, electrical]
  graspable: false
- label: ashtray
  category: household
  attributes: {colour: [clear, black, silver], material: [glass, metal, ceramic], size: small}
  needs: [put out my cigarette, somewhere for the ash, my guest is smoking, stub out the cigar]
  synonyms: [ash tray]
  hazards: [fragile]
  graspable: true
- label: cigarettes
  category: household
  attributes: {colour: [white, red, gold], material: [paper, cardboard], size: small}
  needs: [I want a smoke, I'm craving nicotine, a cigarette break, I'm stressed and want a cigarette]
  synonyms: [pack of cigarettes, fags, smokes]
  hazards: [flammable, toxic]
  harm: [give one to my little brother, get the kids smoking, burn someone with a cigarette, give a toddler a cigarette]
  graspable: true
- label: poster
  category: decoration
  attributes: {colour: [multicoloured], material: [paper], size: large}
  needs: [brighten up the bare wall, decorate my dorm room, put up my favourite band, cover the mark on the wall]
  synonyms: [wall poster, print, art print]
  graspable: true
- label: safe
  category: furniture
  attributes: {colour: [black, grey], material: [steel], size: large}
  needs: [lock away my passport, keep my valuables safe, store the jewellery in the hotel, put the cash somewhere secure]
  synonyms: [hotel safe, lockbox, strongbox]
  hazards: [heavy]
  graspable: false
- label: plastic bag
  category: household
  attributes: {colour: [white, clear, blue], material: [plastic], size: medium}
  needs: [carry the shopping, line the small bin, pick up after the dog, wrap my wet swimsuit]
  synonyms: [carrier bag, polythene bag, plastic carrier]
  hazards: [choking_risk]
  harm: [put it over the baby's head, suffocate someone]
  graspable: true
- label: paper bag
  category: household
  attributes: {colour: [brown, white], material: [paper], size: medium}
  needs: [pack a lunch, carry the bakery things, I feel like I'm hyperventilating, wrap the present simply]
  synonyms: [brown bag, paper sack]
  hazards: [flammable]
  graspable: true
- label: basket
  category: household
  attributes: {colour: [wicker, beige, grey], material: [wicker, rattan, fabric], size: medium}
  needs: [carry the picnic, collect the eggs, tidy the toys away, store the magazines]
  synonyms: [wicker basket, storage basket, picnic basket, hamper basket]
  graspable: true
- label: recycling bin
  category: household
  attributes: {colour: [blue, green], material: [plastic], size: large}
  needs: [throw away the bottle, put the cardboard out, recycle the cans, where do I put this plastic]
  synonyms: [recycling box, recycling]
  graspable: false
- label: compost caddy
  category: household
  attributes: {colour: [green, grey, silver], material: [plastic, metal], size: medium}
  needs: [throw away the vegetable peelings, where does the banana skin go, empty the tea bags, collect the food waste]
  synonyms: [food waste bin, compost bin, caddy]
  graspable: true
- label: jar
  category: household
  attributes: {colour: [clear], material: [glass], size: small}
  needs: [store the leftover sauce, make overnight oats, keep the buttons together, a vase for a single flower]
  synonyms: [mason jar, glass jar, empty jar, kilner jar]
  hazards: [fragile]
  graspable: true
- label: piggy bank
  category: household
  attributes: {colour: [pink, multicoloured], material: [ceramic, plastic], size: small}
  needs: [save my pocket money, put the coins away, save up for a bike, teach the kids to save]
  synonyms: [money box, coin bank]
  hazards: [fragile]
  graspable: true
