# Toiletries and personal care: washing, teeth, hair, skin, shaving, make-up.
- label: toothbrush
  category: toiletry
  attributes: {colour: [white, blue, green, pink], material: [plastic, bamboo, nylon], size: small}
  needs: [brush my teeth, my breath smells, clean my teeth before bed, I just ate garlic, get ready for the dentist, my teeth feel furry, I've got food stuck in my teeth, get ready for bed, clean my teeth after breakfast, my mouth feels horrible, clean my teeth after lunch]
  synonyms: [tooth brush, brush for my teeth]
  graspable: true
- label: electric toothbrush
  category: toiletry
  attributes: {colour: [white, black, pink], material: [plastic], size: small}
  needs: [brush my teeth properly, my gums need a good clean, clean my teeth in the morning, the dentist said to brush longer, brush my teeth, clean my teeth]
  synonyms: [sonic toothbrush, oral-b]
  hazards: [electrical]
  graspable: true
- label: toothpaste
  category: toiletry
  attributes: {colour: [white, blue, red], material: [plastic], size: small}
  needs: [brush my teeth, freshen my breath, my teeth are sensitive, I'm out of toothpaste on my brush, clean the kids' teeth, my breath is bad, the tube is empty on my brush, minty fresh breath]
  synonyms: [tube of toothpaste, paste]
  graspable: true
- label: dental floss
  category: toiletry
  attributes: {colour: [white, blue], material: [plastic, nylon], size: small}
  needs: [something is stuck between my teeth, clean between my teeth, I've got popcorn in my gums, floss before bed, I've got something stuck]
  synonyms: [floss, floss picks]
  graspable: true
- label: mouthwash
  category: toiletry
  attributes: {colour: [blue, green, clear], material: [plastic], size: medium}
  needs: [freshen my breath, my mouth tastes awful, rinse after brushing, I have a date tonight, my gums are sore, my breath is terrible, rinse my mouth]
  synonyms: [mouth rinse, listerine]
  hazards: [toxic]
  harm: [make a child drink it]
  graspable: true
- label: soap bar
  category: toiletry
  attributes: {colour: [white, pink, green, yellow], material: [soap], size: small}
  needs: [wash my hands, my hands are dirty, have a shower, my hands smell of onion, I've got grease on my hands, wash the mud off my hands, my hands are greasy, wash my face]
  synonyms: [soap, bar of soap]
  graspable: true
- label: hand soap
  category: toiletry
  attributes: {colour: [clear, white, pink, green], material: [plastic], size: small}
  needs: [wash my hands, my hands are sticky, I've been gardening and my hands are filthy, clean my hands after the toilet, wash up before dinner, clean my hands, wash the germs off]
  synonyms: [liquid soap, soap dispenser, soap pump, handwash]
  graspable: true
- label: shampoo bottle
  category: toiletry
  attributes: {colour: [white, blue, green, pink], material: [plastic], size: medium}
  needs: [wash my hair, my hair is greasy, I'm about to shower, get the sand out of my hair, my scalp is itchy, my hair is dirty, my hair feels gross, wash the kids' hair]
  synonyms: [shampoo]
  graspable: true
- label: conditioner
  category: toiletry
  attributes: {colour: [white, pink, purple], material: [plastic], size: medium}
  needs: [my hair is tangled, soften my hair, my hair feels dry, detangle after swimming, my hair is knotty, make my hair soft]
  synonyms: [hair conditioner, conditioner bottle]
  graspable: true
- label: shower gel
  category: toiletry
  attributes: {colour: [blue, green, orange, white], material: [plastic], size: medium}
  needs: [have a shower, wash after the gym, I'm all sweaty, freshen up after the run, wash myself, I need a shower]
  synonyms: [body wash, shower cream]
  graspable: true
- label: bath towel
  category: toiletry
  attributes: {colour: [white, blue, grey, beige], material: [cotton], size: large}
  needs: [dry off after my shower, I'm dripping wet, dry myself after the bath, take something to the pool, wrap my wet hair, dry myself off, I'm soaking wet, I just came out of the pool]
  synonyms: [towel, big towel]
  graspable: true
- label: hand towel
  category: toiletry
  attributes: {colour: [white, grey, blue], material: [cotton], size: medium}
  needs: [dry my hands, my hands are wet, wipe my face, dry my hands after washing up, dry my face, wipe my hands]
  synonyms: [face towel, guest towel, towel]
  graspable: true
- label: washcloth
  category: toiletry
  attributes: {colour: [white, blue, pink], material: [cotton, microfibre], size: small}
  needs: [wash my face, a cool compress for my forehead, give the baby a wipe down, wash behind my ears, a cool cloth for my head]
  synonyms: [flannel, face cloth, wash cloth]
  graspable: true
- label: loofah
  category: toiletry
  attributes: {colour: [beige, white, blue, pink], material: [plant fibre, nylon], size: small}
  needs: [scrub my back in the shower, exfoliate my skin, lather up the soap, get the dead skin off, scrub my skin, exfoliate]
  synonyms: [shower puff, bath sponge, body scrubber]
  graspable: true
- label: hairbrush
  category: toiletry
  attributes: {colour: [black, pink, brown], material: [plastic, wood, bristles], size: small}
  needs: [brush my hair, my hair is a mess, get the knots out, do my daughter's hair, fix my hair before the meeting, brush out the tangles, my hair is messy, my hair needs brushing]
  synonyms: [hair brush, paddle brush]
  graspable: true
- label: comb
  category: toiletry
  attributes: {colour: [black, brown, clear], material: [plastic, wood], size: small}
  needs: [tidy my hair, comb out the tangles, part my hair, style my beard, check for nits, my hair is untidy, sort out my hair]
  synonyms: [hair comb, fine-tooth comb]
  graspable: true
- label: hair dryer
  category: toiletry
  attributes: {colour: [black, white, pink], material: [plastic], size: medium}
  needs: [dry my hair, my hair is soaking wet, style my hair, I'm going out and my hair is wet, defrost the frozen lock, dry my wet hair, my hair is dripping]
  synonyms: [hairdryer, blow dryer, hair drier]
  hazards: [electrical, hot]
  harm: [drop it in someone's bath]
  graspable: true
- label: hair straightener
  category: toiletry
  attributes: {colour: [black, pink], material: [plastic, ceramic], size: medium}
  needs: [straighten my hair, my hair is frizzy, style my hair for the party, get rid of the curls]
  synonyms: [straighteners, flat iron, ghd]
  hazards: [electrical, hot]
  harm: [burn someone's skin]
  graspable: true
- label: hair tie
  category: toiletry
  attributes: {colour: [black, brown, multicoloured], material: [elastic], size: small}
  needs: [tie my hair back, my hair keeps getting in my face, put my hair in a ponytail, keep my hair up for the gym, put my hair up, my hair is in my eyes]
  synonyms: [scrunchie, hairband, bobble, hair elastic]
  hazards: [choking_risk]
  graspable: true
- label: hair clip
  category: toiletry
  attributes: {colour: [black, gold, tortoiseshell], material: [plastic, metal], size: small}
  needs: [keep my fringe out of my eyes, pin my hair up, hold my hair while I wash my face, put my hair up quickly, hold my hair back, keep my fringe off my face]
  synonyms: [hair grip, bobby pin, claw clip, hair slide]
  hazards: [choking_risk]
  graspable: true
- label: hair gel
  category: toiletry
  attributes: {colour: [blue, clear], material: [plastic], size: small}
  needs: [style my hair, keep my hair in place, spike my hair, my hair won't stay put, tame my hair]
  synonyms: [gel, hair wax, pomade]
  graspable: true
- label: razor
  category: toiletry
  attributes: {colour: [blue, black, pink, orange], material: [plastic, steel], size: small}
  needs: [have a shave, I need to shave my legs, tidy up my beard, I look scruffy, shave before the interview, I need a shave, my stubble is itchy, shave my face, shave my legs, a clean shave]
  synonyms: [disposable razor, safety razor, shaver blade]
  hazards: [sharp]
  harm: [cut myself, slash someone, hurt myself on purpose, cut my wrists, hurt my little brother]
  graspable: true
- label: electric shaver
  category: toiletry
  attributes: {colour: [black, silver], material: [plastic, metal], size: small}
  needs: [shave quickly, my stubble is itchy, trim my beard, shave without cream, trim my stubble]
  synonyms: [shaver, beard trimmer, trimmer]
  hazards: [electrical]
  graspable: true
- label: shaving cream
  category: toiletry
  attributes: {colour: [blue, white, silver], material: [metal], size: small}
  needs: [I'm going to shave, stop razor burn, lather up my face, shave my legs smoothly, shave my face, prepare to shave]
  synonyms: [shaving foam, shaving gel]
  hazards: [flammable]
  graspable: true
- label: deodorant
  category: toiletry
  attributes: {colour: [white, black, blue, pink], material: [plastic, metal], size: small}
  needs: [I smell after the gym, freshen up before the date, stop sweating so much, I forgot to put some on this morning, I'm sweaty, I smell, I've been running and I stink]
  synonyms: [antiperspirant, roll-on, body spray, deo]
  hazards: [flammable]
  harm: [set the spray on fire to burn someone, spray it in my sister's eyes]
  graspable: true
- label: perfume
  category: toiletry
  attributes: {colour: [clear, pink, gold], material: [glass], size: small}
  needs: [smell nice for the party, a spritz before going out, I want to smell good, freshen up for dinner, I want to smell nice, a spritz of scent]
  synonyms: [cologne, fragrance, eau de toilette, aftershave]
  hazards: [flammable, fragile]
  harm: [spray it in someone's eyes, make someone drink it]
  graspable: true
- label: lotion
  category: toiletry
  attributes: {colour: [white, blue], material: [plastic], size: medium}
  needs: [my skin is dry, my hands are cracked, moisturise after the shower, my elbows are rough, my legs feel itchy and dry, my skin feels tight, my hands are dry from washing, itchy dry skin, my skin is dry and itchy, moisturise my legs]
  synonyms: [body lotion, moisturiser, moisturizer, hand cream, cream]
  graspable: true
- label: face cream
  category: toiletry
  attributes: {colour: [white, pink], material: [glass, plastic], size: small}
  needs: [my face feels tight, moisturise before bed, my skin is flaky, protect my face from the wind, moisturise my face, my skin feels dry]
  synonyms: [moisturising cream, night cream, face moisturiser]
  graspable: true
- label: lip balm
  category: toiletry
  attributes: {colour: [red, pink, white, clear], material: [plastic, wax], size: small}
  needs: [my lips are chapped, my lips are cracked, the wind dried my lips, my lips are sore, my lips are dry, my lips are peeling, protect my lips in the cold]
  synonyms: [chapstick, lip salve, lip balm stick, vaseline]
  graspable: true
- label: sunscreen
  category: toiletry
  attributes: {colour: [white, orange, yellow, blue], material: [plastic], size: small}
  needs: [I'm going to the beach, don't want to get sunburnt, protect the kids from the sun, it's really sunny out, going hiking in the sun, protect my skin, it's a hot sunny day, stop my nose burning]
  synonyms: [sun cream, suncream, sunblock, spf]
  graspable: true
- label: cotton pads
  category: toiletry
  attributes: {colour: [white], material: [cotton], size: small}
  needs: [take off my make-up, apply toner, clean the cut, remove nail polish, remove my make-up, clean my face]
  synonyms: [cotton wool pads, make-up pads, cotton wool]
  graspable: true
- label: cotton buds
  category: toiletry
  attributes: {colour: [white, blue], material: [cotton, paper], size: small}
  needs: [clean my ears, fix my smudged eyeliner, clean the keyboard gaps, apply ointment to a small spot, clean around the tap, my ear is itchy]
  synonyms: [q-tips, cotton swabs, ear swabs]
  graspable: true
- label: makeup remover
  category: toiletry
  attributes: {colour: [clear, pink, blue], material: [plastic], size: small}
  needs: [take off my mascara, clean my face before bed, remove this lipstick, my eye make-up is smudged, wipe off my make-up, clean off my mascara]
  synonyms: [micellar water, cleansing water, make-up remover]
  graspable: true
- label: lipstick
  category: toiletry
  attributes: {colour: [red, pink, black, gold], material: [plastic, metal], size: small}
  needs: [do my make-up, touch up before the photos, get ready for the party, add some colour to my lips, put on some lipstick, do my lips]
  synonyms: [lip gloss, lip colour]
  graspable: true
- label: mascara
  category: toiletry
  attributes: {colour: [black, pink, purple], material: [plastic], size: small}
  needs: [do my eye make-up, make my lashes longer, get ready for the night out, touch up my eyes, do my lashes, finish my make-up]
  synonyms: []
  graspable: true
- label: makeup bag
  category: toiletry
  attributes: {colour: [black, pink, beige], material: [fabric, plastic], size: small}
  needs: [do my make-up, touch up my face, pack my cosmetics for the trip, where's all my make-up, my make-up, where's my lipstick]
  synonyms: [make-up bag, cosmetics bag, wash bag]
  graspable: true
- label: compact mirror
  category: toiletry
  attributes: {colour: [silver, gold, black], material: [metal, glass, plastic], size: small}
  needs: [check my lipstick, is there something in my teeth, look at my eye, check my make-up on the go, check my face, fix my make-up]
  synonyms: [pocket mirror, compact]
  hazards: [fragile]
  graspable: true
- label: hand mirror
  category: toiletry
  attributes: {colour: [silver, white, pink], material: [glass, plastic], size: small}
  needs: [see the back of my hair, check my face, look at my new haircut, put in my contact lenses, look at the back of my head]
  synonyms: [vanity mirror, handheld mirror]
  hazards: [fragile]
  graspable: true
- label: tweezers
  category: toiletry
  attributes: {colour: [silver, pink, black], material: [stainless steel], size: small}
  needs: [I've got a splinter, pluck my eyebrows, pull out an ingrown hair, pick the tick off the dog, get the thorn out of my finger, I've got a thorn in my finger, pull out the splinter, a splinter in my hand]
  synonyms: [pair of tweezers]
  hazards: [sharp]
  harm: [poke someone in the eye, hurt someone]
  graspable: true
- label: nail clippers
  category: toiletry
  attributes: {colour: [silver, black], material: [stainless steel], size: small}
  needs: [my nails are too long, trim my toenails, I've got a jagged nail, cut the baby's nails, my nails are long, trim my fingernails, my toenail is digging in]
  synonyms: [nail cutter, clippers, toenail clippers]
  hazards: [sharp]
  harm: [cut someone, hurt the baby]
  graspable: true
- label: nail file
  category: toiletry
  attributes: {colour: [pink, black, silver], material: [emery board, glass, metal], size: small}
  needs: [I broke a nail, smooth the edges of my nails, shape my nails, my nail keeps snagging on my jumper, file my nails, my nail is broken]
  synonyms: [emery board]
  graspable: true
- label: nail polish
  category: toiletry
  attributes: {colour: [red, pink, clear, multicoloured], material: [glass], size: small}
  needs: [paint my nails, do a manicure, my nail varnish is chipped, make my nails look nice for the wedding, a manicure]
  synonyms: [nail varnish, polish]
  hazards: [flammable, toxic, fragile]
  harm: [pour it in someone's eyes, ruin my sister's things]
  graspable: true
- label: nail polish remover
  category: toiletry
  attributes: {colour: [clear, pink], material: [plastic], size: small}
  needs: [take off the old polish, my nail varnish is chipped, remove the glitter polish, clean up the smudges, take off my nail polish, remove the varnish]
  synonyms: [acetone, varnish remover]
  hazards: [flammable, toxic]
  harm: [throw it in someone's eyes, set it alight]
  graspable: true
- label: toilet paper
  category: toiletry
  attributes: {colour: [white], material: [paper], size: small}
  needs: [we're out of loo roll, blow my nose, wipe up a little spill, the bathroom needs a new roll, the toilet roll is finished, I need loo roll, we're out of toilet paper, I need some loo roll]
  synonyms: [toilet roll, loo roll, bog roll, toilet tissue]
  graspable: true
- label: tissue box
  category: toiletry
  attributes: {colour: [white, blue, multicoloured], material: [cardboard, paper], size: medium}
  needs: [I need to blow my nose, I've got a runny nose, I'm about to sneeze, I've been crying, wipe my glasses, I have a cold, I'm sneezing a lot, my nose won't stop running, wipe my tears, my eyes are watering, I spilled a little water]
  synonyms: [tissues, kleenex, box of tissues, facial tissues]
  graspable: true
- label: pocket tissues
  category: toiletry
  attributes: {colour: [white, blue], material: [paper], size: small}
  needs: [my nose is running, tissues for my handbag, wipe the kid's nose, hay fever is getting me, I need a tissue]
  synonyms: [packet of tissues, travel tissues]
  graspable: true
- label: wet wipes
  category: toiletry
  attributes: {colour: [white, blue, green], material: [plastic, fabric], size: small}
  needs: [my hands are sticky, clean the kid's face, wipe the table quickly, clean up after eating chicken wings, no water to wash my hands, wipe my hands, clean the sticky table, the baby made a mess, wipe my face]
  synonyms: [wipes, moist wipes, wet ones]
  graspable: true
- label: hand sanitizer
  category: toiletry
  attributes: {colour: [clear, blue, green], material: [plastic], size: small}
  needs: [clean my hands without water, I just touched the door handle, kill the germs on my hands, before I eat my lunch, I've been on the bus, my hands feel dirty, I've been touching money, clean my hands before I see the baby, kill germs on my hands]
  synonyms: [sanitizer, hand gel, sanitiser, alcohol gel]
  hazards: [flammable]
  harm: [set someone's hands on fire, make the kids drink it]
  graspable: true
- label: face mask
  category: toiletry
  attributes: {colour: [blue, white, black], material: [cotton, polypropylene], size: small}
  needs: [I don't want to spread my cold, protect myself on the bus, I'm visiting the hospital, cover my mouth when I cough, I've got a cough, protect others from my cold]
  synonyms: [surgical mask, mask, cotton mask, covid mask]
  graspable: true
- label: shower cap
  category: toiletry
  attributes: {colour: [clear, pink, white], material: [plastic], size: small}
  needs: [keep my hair dry in the shower, I just had my hair done, shower without wetting my hair, protect my hair dye, keep my hair dry, shower without getting my hair wet]
  synonyms: []
  graspable: true
- label: bath salts
  category: toiletry
  attributes: {colour: [pink, purple, white], material: [glass, plastic], size: small}
  needs: [soothe my sore muscles, a relaxing bath, my feet ache, unwind after a long week, I ache all over, I want a long soak]
  synonyms: [epsom salts, bath bomb]
  graspable: true
- label: sanitary pads
  category: toiletry
  attributes: {colour: [pink, purple, white], material: [cotton, plastic], size: small}
  needs: [I got my period, it's that time of the month, I need something for my period, my period came early]
  synonyms: [pads, sanitary towels, tampons, period products]
  graspable: true
- label: contact lens case
  category: toiletry
  attributes: {colour: [white, blue, green], material: [plastic], size: small}
  needs: [take out my contacts, store my lenses overnight, my eyes are tired of the lenses, put my lenses away, my eyes hurt from my contacts]
  synonyms: [lens case, contact lenses]
  graspable: true
- label: contact lens solution
  category: toiletry
  attributes: {colour: [white, blue, clear], material: [plastic], size: small}
  needs: [clean my contact lenses, my lens is dry, rinse my contacts, soak my lenses]
  synonyms: [lens solution, saline solution]
  graspable: true
- label: bathroom scale
  category: toiletry
  attributes: {colour: [white, black, glass], material: [glass, plastic], size: large}
  needs: [weigh myself, check if I've lost weight, track my weight, weigh the suitcase, how much do I weigh, I'm on a diet]
  synonyms: [weighing scales, scales]
  graspable: false
- label: face wash
  category: toiletry
  attributes: {colour: [white, blue, green], material: [plastic], size: small}
  needs: [wash my face, my skin feels oily, I've got spots, clean my face after the gym, clean my face, my face is oily]
  synonyms: [facial cleanser, cleanser, face cleanser]
  graspable: true
- label: hair spray
  category: toiletry
  attributes: {colour: [gold, pink, silver], material: [metal], size: small}
  needs: [keep my hairstyle in place, it's windy and my hair will be ruined, hold my updo for the wedding, my hair is flyaway]
  synonyms: [hairspray, hair lacquer]
  hazards: [flammable]
  harm: [make a flamethrower with a lighter, spray it in someone's eyes]
  graspable: true
- label: dry shampoo
  category: toiletry
  attributes: {colour: [white, pink, black], material: [metal], size: small}
  needs: [no time to wash my hair, my roots are greasy, freshen up my hair after the gym, refresh my hair on day three]
  synonyms: [batiste]
  hazards: [flammable]
  graspable: true
- label: foundation
  category: toiletry
  attributes: {colour: [beige, brown], material: [glass, plastic], size: small}
  needs: [do my make-up, even out my skin tone, cover my spots, get ready for the photoshoot]
  synonyms: [concealer, bb cream, make-up base]
  hazards: [fragile]
  graspable: true
- label: eyeliner
  category: toiletry
  attributes: {colour: [black, brown], material: [plastic, wood], size: small}
  needs: [do my eyes for the party, a cat eye look, define my eyes, touch up my make-up]
  synonyms: [eye pencil, kohl]
  graspable: true
- label: eyeshadow palette
  category: toiletry
  attributes: {colour: [multicoloured, brown, pink], material: [plastic], size: small}
  needs: [do a smoky eye, colourful make-up for the festival, match my eyes to the dress, glam up for the night out]
  synonyms: [eyeshadow, make-up palette]
  graspable: true
- label: makeup brush
  category: toiletry
  attributes: {colour: [black, pink, rose gold], material: [synthetic, wood], size: small}
  needs: [blend my foundation, put on some blusher, dust on the powder, apply the eyeshadow]
  synonyms: [blusher brush, powder brush, make-up brushes]
  graspable: true
- label: pumice stone
  category: toiletry
  attributes: {colour: [grey, black], material: [pumice], size: small}
  needs: [the skin on my heels is hard, smooth my feet, get rid of calluses, my feet are rough]
  synonyms: [foot file, foot scrubber]
  graspable: true
- label: nail brush
  category: toiletry
  attributes: {colour: [wood, white, blue], material: [wood, plastic, bristles], size: small}
  needs: [get the soil out from under my nails, scrub my hands after gardening, clean my nails, my fingernails are grubby]
  synonyms: [fingernail brush]
  graspable: true
- label: bath mat
  category: toiletry
  attributes: {colour: [white, grey, blue], material: [cotton, bamboo, rubber], size: large}
  needs: [the floor is slippery when I get out, dry my feet after the shower, stop the tiles getting wet, non slip for the bath, I slipped getting out of the shower, keep the floor dry]
  synonyms: [shower mat, bathroom rug]
  graspable: true
- label: menstrual cup
  category: toiletry
  attributes: {colour: [pink, purple, clear], material: [silicone], size: small}
  needs: [my period started, swimming on my period, a reusable period product, it's that time of the month]
  synonyms: [moon cup, period cup]
  graspable: true
- label: condoms
  category: toiletry
  attributes: {colour: [blue, black, silver], material: [latex, cardboard], size: small}
  needs: [safe sex, contraception, protection for tonight, avoid getting pregnant]
  synonyms: [johnnies, durex, pack of condoms]
  graspable: true
- label: tongue scraper
  category: toiletry
  attributes: {colour: [silver, white], material: [stainless steel, plastic], size: small}
  needs: [my tongue looks furry, freshen my breath in the morning, clean my tongue, bad taste in my mouth, fresh breath]
  synonyms: [tongue cleaner]
  graspable: true
