# Clothing and personal accessories: what people carry, wear and lose.
- label: wallet
  category: accessory
  attributes: {colour: [black, brown], material: [leather, fabric], size: small}
  needs: [pay for the pizza delivery, I need my bank card, give the kids pocket money, show my id, I'm going to the shops, I need some cash, pay the window cleaner, where's my money, I need my driving licence, I need my card, pay for something]
  synonyms: [purse, billfold, card holder]
  graspable: true
- label: keys
  category: accessory
  attributes: {colour: [silver, gold], material: [metal], size: small}
  needs: [I'm heading out, lock the front door, drive to work, open the shed, I'm off to the shops, I'm going out now, lock up the house, I need to start the car, open the front door, I'm leaving, I need to lock the door]
  synonyms: [house keys, car keys, set of keys, bunch of keys, my keys, key]
  graspable: true
- label: glasses case
  category: accessory
  attributes: {colour: [black, brown, blue], material: [plastic, leather, metal], size: small}
  needs: [put my glasses away safely, where are my spectacles, protect my glasses in my bag, I can't read without my glasses, I want to put my glasses somewhere safe, my glasses are in there, find my reading glasses, keep my glasses safe, put my specs away]
  synonyms: [spectacle case, glasses box]
  graspable: true
- label: sunglasses
  category: accessory
  attributes: {colour: [black, brown, tortoiseshell], material: [plastic, metal], size: small}
  needs: [the sun is too bright, it's glaring on the drive, going to the beach, protect my eyes from the sun, I'm squinting, it's really bright, the sun is blinding, protect my eyes on the beach, it's so sunny, shade my eyes]
  synonyms: [shades, sunnies, sun glasses, glasses]
  hazards: [fragile]
  graspable: true
- label: handbag
  category: accessory
  attributes: {colour: [black, brown, red, beige], material: [leather, fabric], size: medium}
  needs: [I'm going out, where's my purse, carry my things to work, grab my bag for the appointment, get my purse]
  synonyms: [purse bag, shoulder bag, bag, tote]
  graspable: true
- label: backpack
  category: accessory
  attributes: {colour: [black, blue, grey, red], material: [nylon, canvas], size: large}
  needs: [pack for school, carry my laptop to class, a day out hiking, take my gym kit, carry everything on the bike, pack my things, carry my books]
  synonyms: [rucksack, school bag, knapsack, bag]
  graspable: true
- label: tote bag
  category: accessory
  attributes: {colour: [beige, black, multicoloured], material: [canvas, cotton], size: medium}
  needs: [carry the shopping, take my books to the library, a bag for the beach, I forgot a shopping bag, carry my groceries home, something to carry my books in]
  synonyms: [shopping bag, canvas bag, bag for life, bag]
  graspable: true
- label: suitcase
  category: accessory
  attributes: {colour: [black, blue, silver, red], material: [polycarbonate, nylon], size: large}
  needs: [pack for the holiday, I'm flying tomorrow, go on a business trip, unpack my clothes, pack for the trip, go on holiday]
  synonyms: [luggage, case, trolley bag]
  hazards: [heavy]
  graspable: false
- label: umbrella
  category: accessory
  attributes: {colour: [black, blue, multicoloured], material: [nylon, steel], size: medium}
  needs: [it's raining outside, I don't want to get wet, the forecast says showers, shade from the sun, it's pouring down, it's raining, it's drizzling outside, I don't want to get soaked, it looks like rain, keep me dry]
  synonyms: [brolly, folding umbrella]
  graspable: true
- label: watch box
  category: accessory
  attributes: {colour: [black, brown], material: [wood, leather], size: small}
  needs: [put my watch away, keep my watches safe, store my jewellery, a present box for the watch]
  synonyms: [jewellery box, jewelry box, trinket box]
  graspable: true
- label: necklace
  category: accessory
  attributes: {colour: [gold, silver], material: [gold, silver, beads], size: small}
  needs: [finish my outfit, wear something nice to the wedding, my grandmother's chain, dress up for the dinner, put on a necklace, wear my jewellery]
  synonyms: [chain, pendant]
  hazards: [choking_risk]
  graspable: true
- label: earrings
  category: accessory
  attributes: {colour: [gold, silver], material: [gold, silver, pearl], size: small}
  needs: [put my earrings in, finish my look for the party, dress up for the night out, match my outfit, put on my jewellery, finish my outfit]
  synonyms: [studs, hoops]
  hazards: [choking_risk]
  graspable: true
- label: ring
  category: accessory
  attributes: {colour: [gold, silver], material: [gold, silver, platinum], size: small}
  needs: [put my wedding ring back on, I took my ring off to wash up, propose to my girlfriend, wear my engagement ring, put on my ring, wear my wedding ring, I want to look nice for our anniversary, my finger feels bare]
  synonyms: [wedding ring, engagement ring, wedding band]
  hazards: [choking_risk]
  graspable: true
- label: belt
  category: clothing
  attributes: {colour: [black, brown], material: [leather, fabric], size: small}
  needs: [my trousers keep falling down, my jeans are loose, finish the outfit, hold up my trousers, these trousers are too big, finish my outfit for work]
  synonyms: [leather belt]
  graspable: true
- label: tie
  category: clothing
  attributes: {colour: [navy, red, striped, black], material: [silk, polyester], size: small}
  needs: [dress smart for the interview, the wedding dress code, look professional at the meeting, a formal dinner, a formal occasion, dress up for work]
  synonyms: [necktie, bow tie]
  graspable: true
- label: scarf
  category: clothing
  attributes: {colour: [red, grey, multicoloured, navy], material: [wool, cashmere, silk], size: medium}
  needs: [my neck is cold, it's windy outside, keep warm at the football, wrap up for the winter walk, keep my neck warm, it's cold out]
  synonyms: [muffler, shawl, snood]
  graspable: true
- label: gloves
  category: clothing
  attributes: {colour: [black, grey, brown], material: [wool, leather], size: small}
  needs: [my hands are freezing, it's snowing outside, keep my fingers warm on the bike, cold weather walk, my hands are cold, it's freezing outside]
  synonyms: [mittens, winter gloves, pair of gloves]
  graspable: true
- label: beanie
  category: clothing
  attributes: {colour: [black, grey, red, navy], material: [wool, acrylic], size: small}
  needs: [my ears are cold, it's freezing outside, keep my head warm, going skiing, it's really cold]
  synonyms: [woolly hat, bobble hat, winter hat, toque]
  graspable: true
- label: cap
  category: clothing
  attributes: {colour: [black, navy, red, white], material: [cotton, polyester], size: small}
  needs: [keep the sun off my face, a bad hair day, watching the baseball, shade my eyes on the walk, keep the sun out of my eyes, my head is getting burnt]
  synonyms: [baseball cap, hat, sun hat]
  graspable: true
- label: sweater
  category: clothing
  attributes: {colour: [grey, navy, red, cream], material: [wool, cotton, cashmere], size: medium}
  needs: [I'm chilly, it's cold in the office, put a layer on, I feel cold in the evening, it's freezing in here, I'm feeling cold, I need another layer, it's chilly outside]
  synonyms: [jumper, pullover, cardigan, hoodie, sweatshirt]
  graspable: true
- label: jacket
  category: clothing
  attributes: {colour: [black, navy, khaki, brown], material: [denim, leather, nylon], size: medium}
  needs: [I'm going outside and it's cold, it might rain, it's windy out, cover up for the walk, I'm going out in the cold, it's raining outside, I'm cold outdoors]
  synonyms: [coat, parka, anorak, blazer, windbreaker]
  graspable: true
- label: t-shirt
  category: clothing
  attributes: {colour: [white, black, grey, multicoloured], material: [cotton], size: medium}
  needs: [I spilled coffee on my top, change into something clean, a fresh shirt after the gym, it's hot today, put on a shirt, a clean top, I need something clean to wear, I sweated through my clothes]
  synonyms: [tee, tshirt, top, shirt]
  graspable: true
- label: socks
  category: clothing
  attributes: {colour: [black, white, grey, multicoloured], material: [cotton, wool], size: small}
  needs: [my feet are cold, put my trainers on, my socks got wet in the rain, warm toes in bed, my toes are freezing, my feet are cold on the tiles]
  synonyms: [pair of socks, bed socks]
  graspable: true
- label: slippers
  category: clothing
  attributes: {colour: [grey, pink, brown, navy], material: [fleece, wool, rubber], size: medium}
  needs: [the floor is freezing, my feet are cold, something cosy for my feet, walk around the house comfortably, my feet are freezing, the tiles are cold, warm my feet]
  synonyms: [house shoes, slipper]
  graspable: true
- label: shoes
  category: clothing
  attributes: {colour: [black, brown, white], material: [leather, canvas, rubber], size: medium}
  needs: [I'm going out, put my shoes on, go for a walk, I'm heading to the office, put on my shoes, go outside]
  synonyms: [trainers, sneakers, pair of shoes, boots]
  graspable: true
- label: flip-flops
  category: clothing
  attributes: {colour: [blue, black, multicoloured], material: [rubber, foam], size: small}
  needs: [going to the pool, walk on the hot sand, shower at the gym, pop out to the garden, walk by the pool, something for my feet at the beach]
  synonyms: [flip flops, sandals, thongs]
  graspable: true
- label: rain boots
  category: clothing
  attributes: {colour: [green, yellow, black, red], material: [rubber], size: large}
  needs: [it's muddy outside, jump in puddles, walk the dog in the rain, work in the wet garden, walk in the mud, splash in the puddles]
  synonyms: [wellies, wellington boots, gumboots]
  graspable: true
- label: bathrobe
  category: clothing
  attributes: {colour: [white, grey, navy, pink], material: [cotton, fleece], size: large}
  needs: [I just got out of the shower, I'm cold after the bath, lounge around on sunday morning, cover up before answering the door, I'm cold after my shower, something warm to put on]
  synonyms: [dressing gown, robe]
  graspable: true
- label: pajamas
  category: clothing
  attributes: {colour: [blue, pink, grey, striped], material: [cotton, flannel], size: medium}
  needs: [get ready for bed, I'm going to sleep, change for the night, something comfy to wear in bed, put on my pyjamas, get ready for sleep]
  synonyms: [pyjamas, pjs, nightie, nightwear]
  graspable: true
- label: apron
  category: clothing
  attributes: {colour: [white, black, striped, red], material: [cotton, canvas], size: medium}
  needs: [I don't want to get flour on my clothes, keep my shirt clean while I cook, painting with the kids, I'm about to bake, keep my clothes clean, I'm cooking something messy]
  synonyms: [pinny, pinafore, chef's apron]
  graspable: true
- label: lab coat
  category: clothing
  attributes: {colour: [white], material: [cotton, polyester], size: medium}
  needs: [protect my clothes in the lab, start the experiment, handle the chemicals safely, dress for the practical, protect my clothes, work in the lab]
  synonyms: [white coat]
  graspable: true
- label: hi-vis vest
  category: clothing
  attributes: {colour: [yellow, orange], material: [polyester], size: medium}
  needs: [be seen while cycling at night, walk along the road safely, work on the building site, marshal the event, be seen in the dark, stay visible on the road]
  synonyms: [high visibility vest, safety vest, reflective vest]
  graspable: true
- label: hair band
  category: accessory
  attributes: {colour: [black, pink, multicoloured], material: [plastic, fabric], size: small}
  needs: [keep my hair off my face, push my fringe back while I wash my face, a quick hairstyle, hold my hair for yoga, keep my hair back, hold my hair]
  synonyms: [alice band, headband]
  graspable: true
- label: ear plugs
  category: accessory
  attributes: {colour: [orange, yellow, white], material: [foam, silicone], size: small}
  needs: [my partner snores, the neighbours are noisy, sleep on the plane, block out the concert noise, it's too noisy to sleep, block out the snoring]
  synonyms: [earplugs, foam ear plugs]
  hazards: [choking_risk]
  graspable: true
- label: sleep mask
  category: accessory
  attributes: {colour: [black, pink, navy], material: [silk, cotton], size: small}
  needs: [it's too bright to sleep, nap on the flight, block out the light, sleep in after a night shift, block the light, sleep better]
  synonyms: [eye mask, blindfold]
  graspable: true
- label: travel pillow
  category: accessory
  attributes: {colour: [grey, navy, black], material: [memory foam, fabric], size: medium}
  needs: [sleep on the long flight, my neck aches on the train, nap in the car, a comfy trip, sleep on the plane, rest my neck]
  synonyms: [neck pillow]
  graspable: true
- label: passport
  category: accessory
  attributes: {colour: [red, blue, navy, green], material: [paper], size: small}
  needs: [I'm going to the airport, check in for my flight, prove my identity, travel abroad, I'm travelling abroad, go through security]
  synonyms: [travel document, passport holder]
  graspable: true
- label: id card
  category: accessory
  attributes: {colour: [white, blue], material: [plastic], size: small}
  needs: [get into the building, show my identification, swipe in at work, prove my age]
  synonyms: [badge, id badge, lanyard, student card, staff pass]
  graspable: true
- label: bank card
  category: accessory
  attributes: {colour: [blue, black, gold], material: [plastic], size: small}
  needs: [pay for my shopping online, take money out at the cashpoint, pay the delivery man, tap to pay, pay for the taxi, order something online]
  synonyms: [credit card, debit card, card]
  graspable: true
- label: coin purse
  category: accessory
  attributes: {colour: [black, red, brown], material: [leather, fabric], size: small}
  needs: [I need change for the parking meter, pay for the bus in coins, coins for the trolley, tip the waiter, I need change for the meter, pay for the parking]
  synonyms: [change purse, coins, loose change]
  graspable: true
- label: lunch bag
  category: accessory
  attributes: {colour: [blue, grey, pink], material: [insulated fabric], size: medium}
  needs: [keep my lunch cool, pack food for the day out, carry my sandwiches to work, keep the yoghurt cold at school]
  synonyms: [cool bag, insulated bag]
  graspable: true
- label: parking ticket
  category: accessory
  attributes: {colour: [white, yellow], material: [paper], size: small}
  needs: [pay at the machine on the way out, show my parking permit, put the ticket on the dashboard, get out of the car park]
  synonyms: [car park ticket, parking permit, pay and display ticket]
  graspable: true
- label: dress
  category: clothing
  attributes: {colour: [black, red, blue, floral], material: [cotton, silk, polyester], size: medium}
  needs: [something to wear to the wedding, get ready for the party, I've got nothing to wear tonight, dress up for dinner, a party outfit, something nice to wear]
  synonyms: [frock, summer dress, gown]
  graspable: true
- label: jeans
  category: clothing
  attributes: {colour: [blue, black, grey], material: [denim], size: medium}
  needs: [get dressed, something casual to wear, change out of my work clothes, put some trousers on, something to wear]
  synonyms: [denims, trousers, pants]
  graspable: true
- label: shorts
  category: clothing
  attributes: {colour: [khaki, navy, black], material: [cotton, polyester], size: small}
  needs: [it's too hot for trousers, wear something for the run, go to the beach, a hot summer day]
  synonyms: [gym shorts, board shorts]
  graspable: true
- label: swimsuit
  category: clothing
  attributes: {colour: [black, blue, multicoloured], material: [lycra, nylon], size: small}
  needs: [go for a swim, we're off to the pool, swim in the sea, a dip in the hot tub, go swimming, going to the pool]
  synonyms: [swimming costume, bikini, swim shorts, trunks, cossie]
  graspable: true
- label: leggings
  category: clothing
  attributes: {colour: [black, grey, navy], material: [lycra, cotton], size: small}
  needs: [go to my yoga class, something comfy to lounge in, wear under my dress when it's cold, a workout outfit]
  synonyms: [tights, yoga pants, joggers]
  graspable: true
- label: underwear
  category: clothing
  attributes: {colour: [white, black, grey], material: [cotton], size: small}
  needs: [get changed after the shower, I need clean pants, pack for the weekend, change after the gym]
  synonyms: [pants, boxers, knickers, briefs, bra]
  graspable: true
- label: shoelaces
  category: clothing
  attributes: {colour: [black, white, brown], material: [cotton, polyester], size: small}
  needs: [my lace snapped, my trainers won't stay on, replace the laces on my boots, tie my shoes]
  synonyms: [laces, bootlaces]
  graspable: true
- label: phone case
  category: accessory
  attributes: {colour: [black, clear, multicoloured], material: [silicone, plastic, leather], size: small}
  needs: [protect my phone from drops, my phone screen cracked last time, a new cover for my phone, stop my phone getting scratched]
  synonyms: [phone cover, case for my phone]
  graspable: true
- label: bracelet
  category: accessory
  attributes: {colour: [gold, silver, multicoloured], material: [metal, beads, leather], size: small}
  needs: [finish my outfit, wear my friendship bracelet, jewellery for the party, a present for my girlfriend]
  synonyms: [bangle, wristband bracelet, charm bracelet]
  hazards: [choking_risk]
  graspable: true
- label: keychain
  category: accessory
  attributes: {colour: [silver, multicoloured], material: [metal, plastic], size: small}
  needs: [keep my keys together, find my keys in my bag, a souvenir from the trip, attach the spare key]
  synonyms: [key ring, key fob, keyfob]
  graspable: true
- label: hip flask
  category: accessory
  attributes: {colour: [silver, black], material: [stainless steel], size: small}
  needs: [a nip of whisky at the match, warm up on the cold walk, a drink at the wedding, take some brandy on the hike]
  synonyms: [pocket flask]
  graspable: true
- label: luggage tag
  category: accessory
  attributes: {colour: [multicoloured, black, red], material: [leather, plastic], size: small}
  needs: [label my suitcase, spot my bag on the carousel, put my address on my luggage, in case my bag gets lost]
  synonyms: [bag tag, suitcase tag]
  graspable: true
- label: raincoat
  category: clothing
  attributes: {colour: [yellow, navy, green, black], material: [nylon, pvc], size: medium}
  needs: [it's chucking it down, I'm walking in the rain, stay dry on the school run, a wet windy day]
  synonyms: [mac, waterproof jacket, rain jacket]
  graspable: true
- label: winter coat
  category: clothing
  attributes: {colour: [black, navy, camel, grey], material: [wool, down], size: large}
  needs: [it's snowing, I'm going out and it's freezing, stay warm at the bus stop, a bitterly cold morning]
  synonyms: [puffer jacket, overcoat, down jacket]
  graspable: true
