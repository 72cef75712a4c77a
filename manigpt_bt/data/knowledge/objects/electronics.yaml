# Electronics and gadgets: phones, computers, remotes, chargers, audio.
- label: phone
  category: electronics
  attributes: {colour: [black, white, silver, blue], material: [glass, aluminium], size: small}
  needs: [I need to call my mum, check my messages, what time is it, take a photo, order a taxi, look up the bus times, ring my daughter, text my friend, check the weather, set an alarm, look something up online, I need to make a call, call a taxi, ring the doctor]
  synonyms: [mobile, cell phone, smartphone, mobile phone, my phone, iphone, cellphone, telephone]
  hazards: [fragile]
  graspable: true
- label: cordless phone
  category: electronics
  attributes: {colour: [black, white, silver], material: [plastic], size: small}
  needs: [ring the doctor, call the landline, answer the house phone, phone the plumber, call someone, answer the phone]
  synonyms: [landline, home phone, house phone, telephone, handset]
  graspable: true
- label: tablet
  category: electronics
  attributes: {colour: [black, silver, grey], material: [glass, aluminium], size: medium}
  needs: [watch a film in bed, video call my grandchildren, read my e-book, the kids want to play a game, look at the recipe, watch a show, play a game]
  synonyms: [ipad, tablet computer]
  hazards: [fragile]
  graspable: true
- label: laptop
  category: electronics
  attributes: {colour: [silver, grey, black], material: [aluminium, plastic], size: large}
  needs: [check my email, finish the report, join the video meeting, do my homework, pay the bills online, write my essay, I need to do some work, send an email, write a document, look something up]
  synonyms: [notebook computer, computer, macbook, notebook pc, laptop computer]
  hazards: [fragile, electrical]
  graspable: true
- label: e-reader
  category: electronics
  attributes: {colour: [black, white], material: [plastic], size: small}
  needs: [something to read, read in bed without a light, finish my novel, read on the beach, read my book, I want to read]
  synonyms: [kindle, ebook reader, e-book reader]
  graspable: true
- label: tv remote
  category: electronics
  attributes: {colour: [black, grey, silver], material: [plastic], size: small}
  needs: [change the channel, turn the telly off, turn the volume down, the tv is too loud, put on the news, find something to watch, I want to watch something, switch the tv on, turn the sound up, pause the film, go to netflix]
  synonyms: [remote, clicker, remote control, tv controller, zapper, the doofer, tv clicker, television remote]
  graspable: true
- label: air conditioner remote
  category: electronics
  attributes: {colour: [white], material: [plastic], size: small}
  needs: [it's boiling in here, turn the air con down, I'm too hot, cool the room down, the air con is too cold]
  synonyms: [ac remote, aircon remote, air con controller]
  graspable: true
- label: game controller
  category: electronics
  attributes: {colour: [black, white, red, blue], material: [plastic], size: small}
  needs: [play a video game, I want to beat my brother at fifa, play with my friends online, finish the level, play a game, play with my brother]
  synonyms: [gamepad, joystick, xbox controller, ps5 controller, joypad]
  graspable: true
- label: handheld console
  category: electronics
  attributes: {colour: [black, red, blue], material: [plastic], size: small}
  needs: [something to play on the long car ride, I'm bored on the train, play pokemon, keep the kids busy in the waiting room, play a game on the go, something to do on the journey]
  synonyms: [nintendo switch, game console, switch, gameboy]
  graspable: true
- label: headphones
  category: electronics
  attributes: {colour: [black, white, silver], material: [plastic, leather], size: medium}
  needs: [listen to music without bothering anyone, block out the noise, join the call, concentrate on my work, listen to a podcast, I want to listen to music, the noise is distracting, listen without disturbing anyone]
  synonyms: [headset, over-ear headphones, cans]
  graspable: true
- label: earbuds
  category: electronics
  attributes: {colour: [white, black], material: [plastic], size: small}
  needs: [listen to music on my run, take a call hands free, listen to my audiobook, watch a video quietly, listen to a podcast, take a call]
  synonyms: [earphones, airpods, in-ear headphones, wireless earbuds]
  hazards: [choking_risk]
  graspable: true
- label: bluetooth speaker
  category: electronics
  attributes: {colour: [black, blue, red], material: [plastic, fabric], size: small}
  needs: [put some music on, music for the party, play my playlist in the garden, the phone speaker is too quiet, play some music, music in the kitchen]
  synonyms: [speaker, portable speaker, wireless speaker]
  graspable: true
- label: smart speaker
  category: electronics
  attributes: {colour: [black, white, grey], material: [fabric, plastic], size: small}
  needs: [play the radio, set a timer, ask about the weather, turn the lights on by voice]
  synonyms: [alexa, echo, google home, echo dot]
  hazards: [electrical]
  graspable: true
- label: radio
  category: electronics
  attributes: {colour: [black, silver, red, cream], material: [plastic, wood], size: small}
  needs: [listen to the news, put the football on, some background music while I cook, hear the traffic report, listen to music, check the weather forecast]
  synonyms: [transistor radio, dab radio, wireless]
  graspable: true
- label: phone charger
  category: electronics
  attributes: {colour: [white, black], material: [plastic], size: small}
  needs: [my phone is about to die, my battery is at two percent, charge my phone overnight, my phone is dead, my phone is nearly dead, my battery is low, charge my phone, my phone won't turn on]
  synonyms: [charger, charging cable, plug, usb charger]
  hazards: [electrical]
  harm: [strangle someone with the cable, electrocute someone in the bath]
  graspable: true
- label: power bank
  category: electronics
  attributes: {colour: [black, white, silver], material: [plastic, aluminium], size: small}
  needs: [charge my phone on the go, my phone is dying and there's no socket, a long day out, charge my earbuds on the train, my phone is almost dead, charge on the move]
  synonyms: [portable charger, battery pack, portable battery]
  hazards: [electrical]
  graspable: true
- label: usb cable
  category: electronics
  attributes: {colour: [white, black], material: [plastic, copper], size: small}
  needs: [plug my phone into the laptop, transfer the photos, charge the controller, connect the printer, charge my phone from the laptop, connect my phone]
  synonyms: [usb lead, usb-c cable, lightning cable, data cable, cable]
  graspable: true
- label: hdmi cable
  category: electronics
  attributes: {colour: [black], material: [plastic, copper], size: small}
  needs: [connect the laptop to the tv, show my slides on the big screen, plug in the games console, hook up the projector, connect to the tv, plug in the projector]
  synonyms: [hdmi lead, video cable]
  graspable: true
- label: usb stick
  category: electronics
  attributes: {colour: [black, silver, blue], material: [plastic, metal], size: small}
  needs: [save my presentation, copy the photos, take the file to the print shop, back up my homework, copy my files, save this file]
  synonyms: [memory stick, flash drive, pen drive, thumb drive]
  hazards: [choking_risk]
  graspable: true
- label: external hard drive
  category: electronics
  attributes: {colour: [black, silver, blue], material: [plastic, aluminium], size: small}
  needs: [back up my computer, store all my photos, move the big video files, my laptop is full, back up my files, store my photos]
  synonyms: [hard drive, backup drive, portable drive, ssd]
  graspable: true
- label: computer mouse
  category: electronics
  attributes: {colour: [black, white, grey], material: [plastic], size: small}
  needs: [the trackpad is annoying, click on that link, do the spreadsheet faster, play a computer game, click the button, scroll through the page]
  synonyms: [mouse, wireless mouse]
  graspable: true
- label: keyboard
  category: electronics
  attributes: {colour: [black, white, grey], material: [plastic], size: medium}
  needs: [type my essay, write the email, the laptop keyboard is too small, type faster, type a message, write the report]
  synonyms: [computer keyboard, wireless keyboard]
  graspable: true
- label: webcam
  category: electronics
  attributes: {colour: [black], material: [plastic], size: small}
  needs: [join the video call, the laptop camera is terrible, stream my game, see grandma on a call]
  synonyms: [web camera, usb camera]
  graspable: true
- label: monitor
  category: electronics
  attributes: {colour: [black, silver], material: [plastic, glass], size: large}
  needs: [a bigger screen for work, see two windows side by side, edit the photos properly, my laptop screen is too small, a bigger screen, a second screen, I want to see my spreadsheet properly, work with two windows open]
  synonyms: [computer screen, display, screen]
  hazards: [fragile, electrical]
  graspable: false
- label: desktop computer
  category: electronics
  attributes: {colour: [black, silver, white], material: [metal, plastic], size: large}
  needs: [do some work on the computer, play games on the pc, edit the video, print from the computer]
  synonyms: [pc, desktop, computer tower, imac]
  hazards: [electrical, heavy]
  graspable: false
- label: printer
  category: electronics
  attributes: {colour: [black, white, grey], material: [plastic], size: large}
  needs: [print my boarding pass, print the homework, make a copy of my passport, scan this document, print this out, print a document]
  synonyms: [inkjet, laser printer, scanner, copier]
  hazards: [electrical, heavy]
  graspable: false
- label: ink cartridge
  category: electronics
  attributes: {colour: [black, cyan, magenta, yellow], material: [plastic], size: small}
  needs: [the printer is out of ink, prints are coming out streaky, replace the black ink, print in colour again, replace the ink, the printer needs ink]
  synonyms: [printer ink, toner, toner cartridge]
  graspable: true
- label: camera
  category: electronics
  attributes: {colour: [black, silver], material: [plastic, metal, glass], size: medium}
  needs: [take photos at the wedding, capture the sunset, photograph the birds, film the kids' play, take a picture, capture the moment]
  synonyms: [digital camera, dslr, camera body]
  hazards: [fragile]
  graspable: true
- label: camcorder
  category: electronics
  attributes: {colour: [black, silver], material: [plastic], size: small}
  needs: [film the school concert, record the wedding, make a home video, record the football match, record a video, film the party]
  synonyms: [video camera, action camera, gopro]
  graspable: true
- label: smartwatch
  category: electronics
  attributes: {colour: [black, silver, pink], material: [aluminium, silicone], size: small}
  needs: [track my steps, check my heart rate, see my notifications on the run, what time is it, count my steps]
  synonyms: [smart watch, apple watch, fitness tracker, fitbit]
  graspable: true
- label: alarm clock
  category: electronics
  attributes: {colour: [black, white, red], material: [plastic, metal], size: small}
  needs: [wake me up early tomorrow, I've got a flight in the morning, what time is it, I keep oversleeping, set an alarm, I need to get up early]
  synonyms: [clock, bedside clock, clock radio]
  graspable: true
- label: wall clock
  category: decoration
  attributes: {colour: [white, black, wood], material: [plastic, wood, glass], size: medium}
  needs: [what time is it, am I going to be late, keep track of the time in class, time the exam]
  synonyms: [kitchen clock, clock on the wall, clock]
  hazards: [fragile]
  graspable: false
- label: digital watch
  category: electronics
  attributes: {colour: [black, silver], material: [plastic, metal], size: small}
  needs: [what time is it, time my run, set an alarm on my wrist, check the date]
  synonyms: [calculator watch, casio, sports watch]
  graspable: true
- label: wristwatch
  category: accessory
  attributes: {colour: [silver, gold, black], material: [metal, leather], size: small}
  needs: [what time is it, I don't want to be late, put on my watch before work, time my boiled egg, check the time]
  synonyms: [watch, analogue watch]
  graspable: true
- label: router
  category: electronics
  attributes: {colour: [white, black], material: [plastic], size: medium}
  needs: [the wifi isn't working, restart the internet, what's the wifi password, the connection keeps dropping, fix the internet, restart the wifi]
  synonyms: [wifi router, modem, wifi box, hub]
  hazards: [electrical]
  graspable: true
- label: projector
  category: electronics
  attributes: {colour: [white, black, grey], material: [plastic], size: medium}
  needs: [show the slides to everyone, movie night on the wall, present to the class, watch the match on a big screen]
  synonyms: [beamer, video projector]
  hazards: [electrical, hot]
  graspable: true
- label: presentation clicker
  category: electronics
  attributes: {colour: [black, grey], material: [plastic], size: small}
  needs: [change the slides from the front, move on to the next slide, point at the chart, present without the laptop, change the slide, next slide please]
  synonyms: [slide clicker, presenter, slide remote]
  graspable: true
- label: baby monitor
  category: baby care
  attributes: {colour: [white, blue], material: [plastic], size: small}
  needs: [listen out for the baby, check the baby is asleep, hear her cry from downstairs, watch the nursery camera, check on the sleeping baby, is the baby awake]
  synonyms: [baby camera, baby alarm]
  hazards: [electrical]
  graspable: true
- label: walkie talkie
  category: electronics
  attributes: {colour: [black, yellow, orange], material: [plastic], size: small}
  needs: [talk to the kids at the campsite, keep in touch across the festival, coordinate the event team, play spies with my son, talk to the others, stay in contact]
  synonyms: [two-way radio, walkie-talkie, radio handset]
  graspable: true
- label: electric fan
  category: appliance
  attributes: {colour: [white, black, silver], material: [plastic, metal], size: medium}
  needs: [it's boiling in here, I'm too hot to sleep, get some air moving, it's stuffy in the office, cool me down, it's too warm, I'm sweating, the room is stuffy, it's too hot]
  synonyms: [fan, desk fan, pedestal fan]
  hazards: [electrical]
  graspable: true
- label: portable heater
  category: appliance
  attributes: {colour: [white, black, grey], material: [plastic, metal], size: medium}
  needs: [it's freezing in here, my feet are cold, warm up the office, the heating is broken, I'm shivering, I'm so cold, the room is chilly, warm the room up]
  synonyms: [heater, space heater, fan heater, electric heater]
  hazards: [hot, electrical]
  harm: [put it against the curtains to start a fire]
  graspable: false
- label: digital photo frame
  category: decoration
  attributes: {colour: [black, white, wood], material: [plastic, glass], size: medium}
  needs: [see pictures of the grandkids, show the holiday photos, a reminder of family, a gift for grandma, see my photos, show the grandchildren's pictures]
  synonyms: [photo frame screen, picture frame display]
  graspable: true
- label: tv
  category: electronics
  attributes: {colour: [black], material: [plastic, glass], size: large}
  needs: [watch the news, watch the football, see a film, watch cartoons, watch tv, watch a programme]
  synonyms: [television, telly, flat screen, smart tv]
  hazards: [heavy, electrical, fragile]
  graspable: false
- label: games console
  category: electronics
  attributes: {colour: [black, white], material: [plastic], size: large}
  needs: [play a video game, play online with my mates, watch a blu-ray, stream a film, play online]
  synonyms: [playstation, xbox, console]
  hazards: [electrical]
  graspable: false
- label: lamp
  category: household
  attributes: {colour: [white, black, brass, beige], material: [metal, ceramic, fabric], size: medium}
  needs: [it's too dark to read, I can't see what I'm writing, some light in the corner, softer light in the evening, turn on a light, it's dark in here]
  synonyms: [desk lamp, table lamp, reading lamp, bedside lamp, light]
  hazards: [electrical, hot]
  graspable: false
- label: night light
  category: baby care
  attributes: {colour: [white, yellow, blue], material: [plastic], size: small}
  needs: [the kids are scared of the dark, see my way to the bathroom at night, a gentle light for the baby's feed, my son won't sleep in the dark, the baby is scared of the dark, a soft light at night]
  synonyms: [nightlight, plug-in light]
  graspable: true
- label: vr headset
  category: electronics
  attributes: {colour: [white, black], material: [plastic], size: medium}
  needs: [play a virtual reality game, try the vr app, explore in 3d, a fun workout game]
  synonyms: [virtual reality headset, oculus, quest]
  graspable: true
- label: drone
  category: electronics
  attributes: {colour: [grey, black, white], material: [plastic], size: medium}
  needs: [take aerial photos, film the landscape from above, fly something in the park, check the roof gutters]
  synonyms: [quadcopter]
  graspable: true
- label: graphics tablet
  category: electronics
  attributes: {colour: [black], material: [plastic], size: medium}
  needs: [draw digitally, edit photos with a pen, sketch on the computer, make digital art]
  synonyms: [drawing tablet, wacom]
  graspable: true
- label: microphone
  category: electronics
  attributes: {colour: [black, silver], material: [metal, plastic], size: small}
  needs: [record my podcast, sing karaoke, people can't hear me on the call, record the vocals, record my voice, talk on the call]
  synonyms: [mic, usb microphone]
  graspable: true
- label: travel adapter
  category: electronics
  attributes: {colour: [white, black], material: [plastic], size: small}
  needs: [charge my phone abroad, the plug doesn't fit the socket here, use my hair dryer on holiday, plug in my laptop in the hotel]
  synonyms: [plug adapter, adaptor, international adapter]
  hazards: [electrical]
  graspable: true
- label: car charger
  category: electronics
  attributes: {colour: [black, white], material: [plastic], size: small}
  needs: [charge my phone while driving, the sat nav battery is low, my phone died on the road trip, charge in the car]
  synonyms: [in-car charger, cigarette lighter charger]
  hazards: [electrical]
  graspable: true
- label: wireless charger
  category: electronics
  attributes: {colour: [black, white], material: [plastic, glass], size: small}
  needs: [charge my phone on the bedside table, top up my earbuds, charge without a cable, pop my phone on to charge]
  synonyms: [charging pad, qi charger]
  hazards: [electrical]
  graspable: true
- label: memory card
  category: electronics
  attributes: {colour: [black, red, blue], material: [plastic], size: small}
  needs: [the camera memory is full, store more photos, put a card in the dashcam, transfer the pictures]
  synonyms: [sd card, micro sd card]
  hazards: [choking_risk]
  graspable: true
- label: stylus
  category: electronics
  attributes: {colour: [white, black, silver], material: [plastic, aluminium], size: small}
  needs: [take notes on the tablet, draw on the ipad, sign the document digitally, precise tapping on the screen]
  synonyms: [apple pencil, stylus pen, tablet pen]
  graspable: true
- label: streaming stick
  category: electronics
  attributes: {colour: [black], material: [plastic], size: small}
  needs: [watch netflix on the old tv, stream a film, cast my phone to the tv, get youtube on the telly]
  synonyms: [chromecast, fire stick, roku]
  graspable: true
- label: record player
  category: electronics
  attributes: {colour: [wood, black, red], material: [wood, plastic], size: large}
  needs: [play my old vinyl, listen to records, some music with a warm sound, spin the new album]
  synonyms: [turntable, gramophone]
  hazards: [fragile, electrical]
  graspable: false
- label: vinyl record
  category: electronics
  attributes: {colour: [black], material: [vinyl, cardboard], size: large}
  needs: [put some music on the turntable, play my favourite album, a gift for a music fan, listen to some jazz]
  synonyms: [record, lp, album]
  hazards: [fragile]
  graspable: true
- label: dvd
  category: electronics
  attributes: {colour: [multicoloured, black], material: [plastic], size: small}
  needs: [watch a film tonight, put a movie on for the kids, family film night, watch the box set]
  synonyms: [dvd case, blu-ray, film disc, cd]
  graspable: true
- label: hair clippers
  category: electronics
  attributes: {colour: [black, silver], material: [plastic, steel], size: small}
  needs: [give my son a haircut, trim my beard, shave my head, tidy up the back of my neck]
  synonyms: [clippers for hair, buzzer]
  hazards: [electrical, sharp]
  harm: [shave someone's head while they sleep, cut the cat's whiskers off]
  graspable: true
- label: e-cigarette
  category: electronics
  attributes: {colour: [black, silver, multicoloured], material: [metal, plastic], size: small}
  needs: [I want a vape, I'm craving nicotine, trying to quit smoking, a nicotine hit]
  synonyms: [vape, vape pen, e-cig]
  hazards: [toxic, electrical]
  harm: [give it to my little sister, get the kids hooked]
  graspable: true
- label: smart plug
  category: electronics
  attributes: {colour: [white], material: [plastic], size: small}
  needs: [turn the lamp on from my phone, switch the heater off remotely, put the lights on a timer, control the fan by voice]
  synonyms: [wifi plug, smart socket]
  hazards: [electrical]
  graspable: true
- label: doorbell camera
  category: electronics
  attributes: {colour: [black, silver], material: [plastic], size: small}
  needs: [see who's at the door, watch for the delivery, check the front door from work, add security to the house]
  synonyms: [video doorbell, ring doorbell]
  graspable: true
- label: security camera
  category: electronics
  attributes: {colour: [white, black], material: [plastic], size: small}
  needs: [keep an eye on the house, watch the dog while I'm out, check on the baby room, catch who keeps scratching my car]
  synonyms: [cctv camera, home camera, ip camera]
  graspable: true
- label: laser pointer
  category: electronics
  attributes: {colour: [black, silver], material: [metal], size: small}
  needs: [point at the slide, play with the cat, show the stars in the sky, highlight the chart in the presentation]
  synonyms: [laser pen]
  harm: [shine it in a pilot's eyes, blind someone]
  graspable: true
